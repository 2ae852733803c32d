"""Tangent frames in both modes and generated normals: accuracy and convergence against analytic
frames, plain-Python references of the XNA loop (float64 and float32), and the hard cases of
the research notes (degenerate UVs, slivers, broken normals, mirrored seams, welded poles,
extreme scales, NaN input), which every mode must survive with valid frames.

MikkTSpace-specific behaviour (splitting, welding, sub-groups) is in test_mikktspace.py, and
the comparison with the reference C in test_mikktspace_peer.py.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import numpy as np
import pytest

import fxcompat.content.frames as frames_module
from fxcompat.content import tangent_frames, uv_sphere
from fxcompat.content.tangents import TangentFrames, generate_normals
from tests.tangent_cases import (
    F64,
    MODES,
    Faces,
    Mesh,
    analytic_tangents,
    angle_in_normal_plane,
    arrays_of,
    assert_valid_frames,
    bumpy_mesh,
    corner_frames,
    grid,
    jittered_torus,
    messy_mesh,
    mirrored_sheet,
    plus_z,
    torus_mesh,
    unit_quad,
    welded_pole_sphere,
)

# --- helpers -----------------------------------------------------------------------------------


def torus_errors(segments: int, mode: str = "xna") -> dict[str, F64]:
    """Angle errors (degrees) of tangents and binormals on the torus grid, by region."""
    positions, normals, uvs, faces = torus_mesh(segments)
    frames = tangent_frames(positions, normals, uvs, faces, mode=mode)
    uvs, normals = uvs[frames.source], normals[frames.source]
    u, v = uvs[:, 0], uvs[:, 1]
    theta, phi = 2 * np.pi * u, 2 * np.pi * v
    binormal = np.stack(
        [-np.sin(phi) * np.cos(theta), -np.sin(phi) * np.sin(theta), np.cos(phi)], 1
    )
    interior = (u > 0) & (u < 1) & (v > 0) & (v < 1)
    u_seam = ((u == 0) | (u == 1)) & (v > 0) & (v < 1)
    e_t = angle_in_normal_plane(frames.tangents.astype(np.float64), analytic_tangents(uvs), normals)
    e_b = angle_in_normal_plane(frames.binormals.astype(np.float64), binormal, normals)
    return {
        "tangent": e_t[interior],
        "binormal": e_b[interior],
        "tangent_seam": e_t[u_seam],
        "handedness": frames.handedness,
    }


def interior_error(mesh: Mesh, mode: str, band: tuple[float, float] = (0.0, 1.0)) -> F64:
    """Tangent errors (degrees) at the vertices off the u seam with band[0] < v < band[1]."""
    positions, normals, uvs, faces = mesh
    frames = tangent_frames(positions, normals, uvs, faces, mode=mode)
    uvs, normals = uvs[frames.source], normals[frames.source]
    u, v = uvs[:, 0], uvs[:, 1]
    inside = (u > 0) & (u < 1) & (v > band[0]) & (v < band[1])
    tangents = frames.tangents.astype(np.float64)
    return angle_in_normal_plane(tangents, analytic_tangents(uvs), normals)[inside]


def joined(meshes: list[Mesh]) -> Mesh:
    """One mesh made of `meshes` side by side, their faces re-indexed."""
    offsets = np.cumsum([0] + [len(mesh[0]) for mesh in meshes[:-1]])
    return (
        np.vstack([mesh[0] for mesh in meshes]),
        np.vstack([mesh[1] for mesh in meshes]),
        np.vstack([mesh[2] for mesh in meshes]),
        np.vstack([mesh[3] + offset for mesh, offset in zip(meshes, offsets, strict=True)]),
    )


def order(coarse: float, fine: float, doublings: int = 1) -> float:
    """Observed convergence order between two errors `doublings` grid doublings apart."""
    return math.log2(coarse / fine) / doublings


# --- accuracy and convergence on analytic surfaces ---------------------------------------------


def test_torus_64x32_interior_tangents_and_binormals_within_a_tenth_of_a_degree() -> None:
    errors = torus_errors(64)
    assert errors["tangent"].max() < 0.1
    assert errors["binormal"].max() < 0.1
    assert errors["tangent"].mean() < 0.05
    assert np.all(errors["handedness"] == 1.0)


def test_xna_torus_interior_error_converges_at_second_order_from_16_to_128() -> None:
    # Research notes §3: 0.94, 0.25, 0.066, 0.0166 degrees; order -> 2 on the symmetric grid.
    maxima = [torus_errors(n)["tangent"].max() for n in (16, 32, 64, 128)]
    orders = [order(a, b) for a, b in itertools.pairwise(maxima)]
    assert all(1.8 <= o <= 2.2 for o in orders), orders


def test_mikktspace_torus_interior_is_exact_up_to_rounding() -> None:
    # On an axis-aligned grid of a surface of revolution the angle-weighted unit chords pair
    # symmetrically (research notes §3), so only the float32 rounding of the inputs is left:
    # no order to measure, just an error far below the XNA mode's.
    for segments in (16, 64, 128):
        errors = torus_errors(segments, "mikktspace")
        assert errors["tangent"].max() < 1e-3 and errors["binormal"].max() < 1e-3
        assert np.all(errors["handedness"] == 1.0)


@pytest.mark.parametrize("mode", MODES)
def test_torus_unwelded_seam_error_is_half_a_column_angle(mode: str) -> None:
    # One-sided stencil at the duplicated u = 0/1 column: exactly 180/N degrees.
    for segments in (32, 64):
        seam = torus_errors(segments, mode)["tangent_seam"]
        assert seam.max() <= 180.0 / segments * (1 + 1e-3)


@pytest.mark.parametrize("mode", MODES)
def test_jittered_torus_interior_converges_at_first_order(mode: str) -> None:
    # An irregular grid leaves the first-order terms of both stencils: e(N) ~ 1/N (observed max
    # orders 0.9 - 1.0 from N = 32 on, mean orders 1.0 - 1.1, both modes).
    errors = {n: interior_error(jittered_torus(n), mode) for n in (32, 128)}
    assert order(errors[32].max(), errors[128].max(), 2) >= 0.8
    assert order(errors[32].mean(), errors[128].mean(), 2) >= 0.9
    assert errors[128].max() < 1.0


def test_xna_sphere_near_pole_error_converges_at_first_order() -> None:
    # The unequal weights near the poles leave O(h): 1.82, 0.93, 0.47 degrees (notes §3).
    maxima = [interior_error(arrays_of(uv_sphere(n, n // 2)), "xna").max() for n in (32, 64, 128)]
    assert all(order(a, b) >= 0.95 for a, b in itertools.pairwise(maxima)), maxima
    assert maxima[-1] < 0.5


def test_mikktspace_sphere_is_exact_up_to_rounding_even_near_the_poles() -> None:
    for segments in (16, 64):
        assert (
            interior_error(arrays_of(uv_sphere(segments, segments // 2)), "mikktspace").max() < 1e-3
        )


@pytest.mark.parametrize("mode", MODES)
def test_sphere_frames_have_negative_handedness_with_d3d_uvs(mode: str) -> None:
    # u east, v south (D3D v grows down the texture): T x B = -N, so w = -1, with no fallback
    # at the per-column pole vertices.
    positions, normals, uvs, faces = arrays_of(uv_sphere(32, 16))
    frames = tangent_frames(positions, normals, uvs, faces, mode=mode)
    assert_valid_frames(frames)
    assert np.all(frames.handedness == -1.0)
    assert not frames.fallback.any()
    assert len(frames.source) == len(positions)
    body = (uvs[:, 1] > 0.2) & (uvs[:, 1] < 0.8) & (uvs[:, 0] > 0) & (uvs[:, 0] < 1)
    error = angle_in_normal_plane(
        frames.tangents.astype(np.float64), analytic_tangents(uvs), normals
    )
    assert error[body].max() < 1.0


# --- handedness --------------------------------------------------------------------------------


@pytest.mark.parametrize("mode", MODES)
def test_quad_with_uv_equal_to_xy_has_positive_handedness(mode: str) -> None:
    positions, faces = unit_quad()
    frames = tangent_frames(positions, plus_z(4), positions[:, :2], faces, mode=mode)
    np.testing.assert_allclose(frames.tangents, np.tile([1, 0, 0], (4, 1)), atol=1e-7)
    np.testing.assert_allclose(frames.binormals, np.tile([0, 1, 0], (4, 1)), atol=1e-7)
    assert np.all(frames.handedness == 1.0)


@pytest.mark.parametrize("mode", MODES)
def test_quad_with_mirrored_u_has_negative_handedness(mode: str) -> None:
    positions, faces = unit_quad()
    uvs = np.stack([1.0 - positions[:, 0], positions[:, 1]], axis=1)
    frames = tangent_frames(positions, plus_z(4), uvs, faces, mode=mode)
    np.testing.assert_allclose(frames.tangents, np.tile([-1, 0, 0], (4, 1)), atol=1e-7)
    np.testing.assert_allclose(frames.binormals, np.tile([0, 1, 0], (4, 1)), atol=1e-7)
    assert np.all(frames.handedness == -1.0)


# --- plain-Python references of the XNA loop ---------------------------------------------------


def xna_reference(
    positions: F64, normals: F64, uvs: F64, faces: Faces, scalar: type = float
) -> tuple[list[list[float]], list[list[float]], list[float]]:
    """CalculateTangentFrames written as per-triangle and per-vertex loops over `scalar`s:
    Python floats, or np.float32 for XNA's own float arithmetic."""
    count = len(positions)
    p = [[scalar(c) for c in row] for row in positions.tolist()]
    w = [[scalar(c) for c in row] for row in uvs.tolist()]
    tan1 = [[scalar(0)] * 3 for _ in range(count)]
    tan2 = [[scalar(0)] * 3 for _ in range(count)]
    for i1, i2, i3 in faces.tolist():
        e1 = [p[i2][k] - p[i1][k] for k in range(3)]
        e2 = [p[i3][k] - p[i1][k] for k in range(3)]
        s1, s2 = w[i2][0] - w[i1][0], w[i3][0] - w[i1][0]
        t1, t2 = w[i2][1] - w[i1][1], w[i3][1] - w[i1][1]
        det = s1 * t2 - s2 * t1
        if det == 0:
            continue
        r = scalar(1) / det
        sdir = [(t2 * e1[k] - t1 * e2[k]) * r for k in range(3)]
        tdir = [(s1 * e2[k] - s2 * e1[k]) * r for k in range(3)]
        for i in (i1, i2, i3):
            for k in range(3):
                tan1[i][k] += sdir[k]
                tan2[i][k] += tdir[k]

    def cross(a: list[float], b: list[float]) -> list[float]:
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    tangents, binormals, signs = [], [], []
    for i in range(count):
        n = [scalar(c) for c in normals[i].tolist()]
        length = scalar(math.sqrt(sum(c * c for c in n)))
        n = [c / length for c in n]
        t = tan1[i]
        n_dot_t = sum(n[k] * t[k] for k in range(3))
        gs = [t[k] - n[k] * n_dot_t for k in range(3)]
        gs_length = scalar(math.sqrt(sum(c * c for c in gs)))
        tangent = [c / gs_length for c in gs]
        sign = -1.0 if sum(a * b for a, b in zip(cross(n, t), tan2[i], strict=True)) < 0 else 1.0
        tangents.append(tangent)
        binormals.append([sign * c for c in cross(n, tangent)])
        signs.append(sign)
    return tangents, binormals, signs


def test_vectorized_frames_match_plain_python_reference_loop() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    frames = tangent_frames(positions, normals, uvs, faces)
    tangents, binormals, signs = xna_reference(positions, normals, uvs, faces)
    assert not frames.fallback.any()
    np.testing.assert_allclose(frames.tangents, tangents, atol=2e-7)
    np.testing.assert_allclose(frames.binormals, binormals, atol=2e-7)
    np.testing.assert_array_equal(frames.handedness, signs)


@pytest.mark.parametrize(
    "mesh",
    [
        pytest.param(lambda: bumpy_mesh(), id="bumpy"),
        pytest.param(lambda: torus_mesh(12), id="torus"),
        pytest.param(lambda: arrays_of(uv_sphere(12, 6)), id="sphere"),
    ],
)
def test_xna_mode_is_within_one_ulp_of_a_float32_reference_loop(mesh: Callable[[], Mesh]) -> None:
    # XNA computes in float32; this mode computes in float64 and rounds once, so it is the
    # more accurate of the two, and still within one float32 ulp of 1.0 (1.2e-7, the spacing
    # of the largest components of a unit vector) of the float32 loop.
    positions, normals, uvs, faces = mesh()
    positions, normals, uvs = (a.astype(np.float32) for a in (positions, normals, uvs))
    frames = tangent_frames(positions, normals, uvs, faces)
    tangents, binormals, signs = xna_reference(positions, normals, uvs, faces, np.float32)
    ulp = float(np.spacing(np.float32(1.0)))
    assert np.abs(frames.tangents - np.array(tangents, dtype=np.float32)).max() <= ulp
    assert np.abs(frames.binormals - np.array(binormals, dtype=np.float32)).max() <= ulp
    np.testing.assert_array_equal(frames.handedness, signs)


# --- invariants --------------------------------------------------------------------------------


def reordered(faces: Faces, seed: int = 3) -> tuple[Faces, Faces]:
    """`faces` shuffled, and shuffled with each triangle's corners rotated."""
    rng = np.random.default_rng(seed)
    shuffled = faces[rng.permutation(len(faces))]
    shift = rng.integers(0, 3, len(faces))
    rotated = np.stack([np.roll(f, s) for f, s in zip(shuffled, shift, strict=True)])
    return shuffled, rotated


def test_xna_frames_do_not_depend_on_face_order_corner_rotation_or_winding() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base = tangent_frames(positions, normals, uvs, faces)
    for variant in (*reordered(faces), reordered(faces)[1][:, ::-1]):
        frames = tangent_frames(positions, normals, uvs, variant)
        np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-6)
        np.testing.assert_allclose(frames.binormals, base.binormals, atol=1e-6)
        np.testing.assert_array_equal(frames.handedness, base.handedness)


@pytest.mark.parametrize("mode", MODES)
def test_frames_are_deterministic(mode: str) -> None:
    mesh = welded_pole_sphere()
    first, second = (tangent_frames(*mesh, mode=mode) for _ in range(2))
    for name in ("tangents", "binormals", "handedness", "fallback", "source", "faces"):
        np.testing.assert_array_equal(getattr(first, name), getattr(second, name))
    assert first.report == second.report


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize(
    "mesh",
    [
        # Edges too long for float32 (MikkTSpace mode computes them again, scaled by the
        # largest edge of the whole mesh) beside short ones.
        pytest.param(lambda: joined([welded_pole_sphere(1e30), torus_mesh(16)]), id="1e30-and-1"),
        # Degenerate and zero-UV-area triangles, non-manifold edges, welded copies.
        pytest.param(
            lambda: joined([torus_mesh(16), *(messy_mesh(seed) for seed in range(20))]),
            id="torus-and-messy",
        ),
    ],
)
def test_frames_do_not_depend_on_the_blocks_the_faces_are_worked_in(
    mode: str, mesh: Callable[[], Mesh], monkeypatch: pytest.MonkeyPatch
) -> None:
    # Meshes of more than FACE_BLOCK faces are worked through block by block: every bit of the
    # result must be the one a single block gives.
    positions, normals, uvs, faces = mesh()
    whole = tangent_frames(positions, normals, uvs, faces, mode=mode)
    assert len(faces) < frames_module.FACE_BLOCK
    monkeypatch.setattr(frames_module, "FACE_BLOCK", 7)
    blocked = tangent_frames(positions, normals, uvs, faces, mode=mode)
    fields = ("tangents", "binormals", "handedness", "normals", "fallback", "cancelled")
    for name in (*fields, "source", "faces"):
        np.testing.assert_array_equal(getattr(blocked, name), getattr(whole, name), err_msg=name)
    assert blocked.report == whole.report


# --- hard cases --------------------------------------------------------------------------------


@pytest.mark.parametrize("mode", MODES)
def test_zero_uv_area_gives_fallback_n_cross_x_with_positive_handedness(mode: str) -> None:
    positions, faces = unit_quad()
    frames = tangent_frames(positions, plus_z(4), np.full((4, 2), 0.25), faces, mode=mode)
    assert_valid_frames(frames)
    assert frames.fallback.all() and len(frames.source) == 4
    assert not frames.cancelled.any()
    np.testing.assert_allclose(frames.tangents, np.tile([0, 1, 0], (4, 1)))  # (+Z) x X
    np.testing.assert_allclose(frames.binormals, np.tile([-1, 0, 0], (4, 1)))  # N x T
    assert np.all(frames.handedness == 1.0)
    assert frames.report["zero_uv_area_triangles"] == 2
    assert frames.report["fallback_axis"] == 4


@pytest.mark.parametrize("mode", MODES)
def test_zero_uv_area_with_normal_along_x_falls_back_to_n_cross_y(mode: str) -> None:
    positions, faces = unit_quad()
    normals = np.tile([1.0, 0.0, 0.0], (4, 1))
    frames = tangent_frames(positions, normals, np.zeros((4, 2)), faces, mode=mode)
    assert_valid_frames(frames)
    np.testing.assert_allclose(frames.tangents, np.tile([0, 0, 1], (4, 1)))  # X x Y
    np.testing.assert_allclose(frames.binormals, np.tile([0, -1, 0], (4, 1)))


@pytest.mark.parametrize("mode", MODES)
def test_collinear_uvs_give_the_fallback_frame(mode: str) -> None:
    positions, faces = unit_quad()
    uvs = np.stack([positions[:, 0], np.full(4, 0.5)], axis=1)  # v constant: det = 0
    frames = tangent_frames(positions, plus_z(4), uvs, faces, mode=mode)
    assert_valid_frames(frames)
    assert frames.fallback.all()
    assert frames.report["zero_uv_area_triangles"] == 2


def test_xna_tangent_parallel_to_normal_falls_back_to_the_axis_frame() -> None:
    # N = +X on an XY quad with uv = xy: dP/du = X is along N, where XNA normalizes zero.
    positions, faces = unit_quad()
    normals = np.tile([1.0, 0.0, 0.0], (4, 1))
    frames = tangent_frames(positions, normals, positions[:, :2], faces)
    assert_valid_frames(frames)
    assert frames.fallback.all()
    np.testing.assert_allclose(frames.tangents, np.tile([0, 0, 1], (4, 1)))
    assert np.all(frames.handedness == 1.0)


def test_mikktspace_tangent_parallel_to_normal_comes_from_the_binormal() -> None:
    # The reference leaves a zero tangent here; dP/dv = Y is still in the normal plane, so
    # T = w (B x N) = Y x X = -Z, and B = w (N x T) = Y as the UVs say.
    positions, faces = unit_quad()
    normals = np.tile([1.0, 0.0, 0.0], (4, 1))
    frames = tangent_frames(positions, normals, positions[:, :2], faces, mode="mikktspace")
    assert_valid_frames(frames)
    assert frames.fallback.all() and frames.report["fallback_binormal"] == 4
    np.testing.assert_allclose(frames.tangents, np.tile([0, 0, -1], (4, 1)), atol=1e-7)
    np.testing.assert_allclose(frames.binormals, np.tile([0, 1, 0], (4, 1)), atol=1e-7)


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("bad_normal", [(0.0, 0.0, 0.0), (np.nan, 0.0, 1.0), (np.inf, 1.0, 0.0)])
def test_zero_or_non_finite_normal_is_replaced_by_the_face_normal(
    mode: str, bad_normal: tuple[float, float, float]
) -> None:
    positions, faces = unit_quad()
    normals = plus_z(4)
    normals[2] = bad_normal
    frames = tangent_frames(positions, normals, positions[:, :2], faces, mode=mode)
    assert_valid_frames(frames)
    np.testing.assert_allclose(frames.normals[2], [0, 0, 1])  # the quad's own face normal
    np.testing.assert_allclose(frames.tangents[2], [1, 0, 0], atol=1e-7)
    assert frames.report["normals_replaced"] == 1


@pytest.mark.parametrize("mode", MODES)
def test_non_unit_normals_are_renormalized(mode: str) -> None:
    positions, faces = unit_quad()
    tilted = np.tile([0.3, 0.0, 1.0], (4, 1))
    unit_normals = tilted / np.linalg.norm(tilted[0])
    unit = tangent_frames(positions, unit_normals, positions[:, :2], faces, mode=mode)
    long = tangent_frames(positions, 5.0 * tilted, positions[:, :2], faces, mode=mode)
    assert_valid_frames(long)
    np.testing.assert_allclose(long.tangents, unit.tangents, atol=1e-7)
    np.testing.assert_allclose(long.normals, unit.normals, atol=1e-7)


@pytest.mark.parametrize("mode", MODES)
def test_unreferenced_vertex_gets_the_fallback_frame_not_zeros(mode: str) -> None:
    positions, faces = unit_quad()
    positions = np.vstack([positions, [[5.0, 5.0, 5.0], [6.0, 6.0, 6.0]]])
    normals = np.vstack([plus_z(4), [[0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]])
    uvs = np.vstack([positions[:4, :2], [[0.0, 0.0], [0.0, 0.0]]])
    frames = tangent_frames(positions, normals, uvs, faces, mode=mode)
    assert_valid_frames(frames)
    assert frames.fallback.tolist() == [False] * 4 + [True, True]
    np.testing.assert_allclose(frames.tangents[4], [0, 0, -1])  # (+Y) x X
    np.testing.assert_allclose(frames.normals[5], [0, 0, 1])  # no face: the fixed fallback
    np.testing.assert_allclose(frames.tangents[5], [0, 1, 0])
    assert frames.report["unreferenced"] == 2 and frames.report["fallback_axis"] == 2


@pytest.mark.parametrize("mode", MODES)
def test_sliver_triangle_isolated_and_attached_stays_finite(mode: str) -> None:
    sliver = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    uvs = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]])
    alone = tangent_frames(sliver, plus_z(3), uvs, np.array([[0, 1, 2]]), mode=mode)
    assert_valid_frames(alone)
    positions, faces = unit_quad()
    extra = np.vstack([positions, [[2.0, 0.0, 0.0]]])
    extra_uv = np.vstack([positions[:, :2], [[2.0, 0.5]]])
    with_sliver = np.vstack([faces, [[0, 1, 4]]])  # vertices 0, 1 and 4 are collinear
    attached = tangent_frames(extra, plus_z(5), extra_uv, with_sliver, mode=mode)
    without = tangent_frames(positions, plus_z(4), positions[:, :2], faces, mode=mode)
    assert_valid_frames(attached)
    untouched = [2, 3]
    np.testing.assert_allclose(attached.tangents[untouched], without.tangents[untouched])


def test_mikktspace_sliver_corners_of_zero_angle_use_equal_weights() -> None:
    # The reference gives the two 0-degree corners a zero tangent (all weights are zero); the
    # sliver's own dP/du, +X, is still defined.
    sliver = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    uvs = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]])
    frames = tangent_frames(sliver, plus_z(3), uvs, np.array([[0, 1, 2]]), mode="mikktspace")
    assert frames.fallback.tolist() == [True, False, True]
    assert frames.report["fallback_unweighted"] == 2
    np.testing.assert_allclose(frames.tangents, np.tile([1, 0, 0], (3, 1)), atol=1e-7)


def coincident_case() -> tuple[Mesh, Mesh]:
    """A 3 x 3 grid, and the same grid with a triangle whose corners 4 and 9 coincide (9 is a
    copy of the centre with another UV, so the remaining edge is diagonal in UV)."""
    positions, faces = grid(np.linspace(0, 1, 3), np.linspace(0, 1, 3))
    plain = (positions, plus_z(9), positions[:, :2], faces)
    with_copy = np.vstack([positions, positions[4]])
    uvs = np.vstack([positions[:, :2], [[0.6, 0.4]]])
    return plain, (with_copy, plus_z(10), uvs, np.vstack([faces, [[4, 9, 5]]]))


@pytest.mark.parametrize("mode", MODES)
def test_coincident_position_triangle_stays_finite(mode: str) -> None:
    # XNA adds the remaining edge's (P2 - P0) / (u2 - u0)-like vector: biased but defined.
    frames = tangent_frames(*coincident_case()[1], mode=mode)
    assert_valid_frames(frames)


def test_mikktspace_coincident_triangle_leaves_the_other_vertices_unchanged() -> None:
    plain, degenerate = coincident_case()
    without = tangent_frames(*plain, mode="mikktspace")
    frames = tangent_frames(*degenerate, mode="mikktspace")
    np.testing.assert_array_equal(frames.tangents[:9], without.tangents)
    assert frames.report["degenerate_triangles"] == 1
    assert frames.fallback.tolist() == [False] * 9 + [True]  # vertex 9 has no other corner


def test_xna_mirror_seam_shared_by_both_halves_is_flagged_cancelled() -> None:
    positions, normals, uvs, faces = mirrored_sheet()
    frames = tangent_frames(positions, normals, uvs, faces)
    assert_valid_frames(frames)
    seam = positions[:, 0] == 0
    np.testing.assert_array_equal(frames.cancelled, seam)
    # The middle seam vertex sees three triangles per side: the sums cancel exactly.
    assert frames.fallback[seam].tolist() == [False, True, False]
    left, right = positions[:, 0] < 0, positions[:, 0] > 0
    assert np.all(frames.handedness[left] == -1.0)
    assert np.all(frames.handedness[right] == 1.0)
    np.testing.assert_allclose(frames.tangents[left], np.tile([-1, 0, 0], (left.sum(), 1)))


def split_mirrored_sheet() -> tuple[Mesh, Faces, Faces]:
    """`mirrored_sheet` with the seam vertices duplicated for the left half; the seam vertices
    (now only on the right) and their copies."""
    positions, _, _, faces = mirrored_sheet()
    seam = np.flatnonzero(positions[:, 0] == 0)
    copies = len(positions) + np.arange(len(seam))
    left_faces = positions[faces, 0].max(axis=1) <= 0
    remap = np.arange(len(positions) + len(seam))
    remap[seam] = copies
    faces = np.where(left_faces[:, None], remap[faces], faces)
    positions = np.vstack([positions, positions[seam]])
    uvs = np.stack([np.abs(positions[:, 0]), positions[:, 1]], axis=1)
    return (positions, plus_z(len(positions)), uvs, faces), seam, copies


@pytest.mark.parametrize("mode", MODES)
def test_mirror_seam_split_into_two_vertices_has_no_cancellation(mode: str) -> None:
    mesh, seam, copies = split_mirrored_sheet()
    frames = tangent_frames(*mesh, mode=mode)
    assert_valid_frames(frames)
    assert not frames.cancelled.any() and not frames.fallback.any()
    assert len(frames.source) == len(mesh[0])  # nothing left to split
    assert np.all(frames.handedness[copies] == -1.0)
    assert np.all(frames.handedness[seam] == 1.0)


@pytest.mark.parametrize("mode", MODES)
def test_welded_pole_is_valid_and_independent_of_scale(mode: str) -> None:
    base = tangent_frames(*welded_pole_sphere(1.0), mode=mode)
    assert_valid_frames(base)
    if mode == "xna":
        assert base.fallback[0] and base.cancelled[0]
    for scale in (1e-6, 1e6):
        frames = tangent_frames(*welded_pole_sphere(scale), mode=mode)
        np.testing.assert_array_equal(frames.fallback, base.fallback)
        np.testing.assert_array_equal(frames.faces, base.faces)
        np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-6)
        np.testing.assert_array_equal(frames.handedness, base.handedness)


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("scale", [1e-25, 1e-20, 1e-6, 1e6, 1e20])
def test_uniform_position_scale_does_not_change_frames(mode: str, scale: float) -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base = tangent_frames(positions, normals, uvs, faces, mode=mode)
    scaled = (positions * scale).astype(np.float32)  # float32 input, as MeshData holds
    frames = tangent_frames(scaled, normals, uvs, faces, mode=mode)
    assert_valid_frames(frames)
    np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-5)
    np.testing.assert_array_equal(frames.handedness, base.handedness)


@pytest.mark.parametrize("mode", MODES)
def test_uv_scale_and_offset_do_not_change_frames(mode: str) -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base = tangent_frames(positions, normals, uvs, faces, mode=mode)
    for changed in (uvs * 1e-6, uvs + 1e6):
        frames = tangent_frames(positions, normals, changed, faces, mode=mode)
        np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-6)
        np.testing.assert_array_equal(frames.handedness, base.handedness)


@pytest.mark.parametrize("mode", MODES)
def test_random_messy_meshes_give_valid_frames(mode: str) -> None:
    # Coincident positions, zero UV areas, non-manifold edges, both windings, welded copies.
    for seed in range(150):
        positions, normals, uvs, faces = messy_mesh(seed)
        frames = tangent_frames(positions, normals, uvs, faces, mode=mode)
        assert_valid_frames(frames)
        np.testing.assert_array_equal(frames.source[frames.faces], faces)


@pytest.mark.parametrize("mode", MODES)
def test_meshes_without_faces_or_vertices_give_empty_or_fallback_frames(mode: str) -> None:
    no_faces = np.zeros((0, 3), dtype=np.int64)
    empty = tangent_frames(
        np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 2)), no_faces, mode=mode
    )
    assert empty.tangents.shape == (0, 3) and empty.faces.shape == (0, 3)
    positions, _ = unit_quad()
    lone = tangent_frames(positions, plus_z(4), positions[:, :2], no_faces, mode=mode)
    assert_valid_frames(lone)
    assert lone.fallback.all() and lone.report["unreferenced"] == 4


# --- errors ------------------------------------------------------------------------------------


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_position_raises_value_error_naming_the_vertex(mode: str, bad: float) -> None:
    positions, faces = unit_quad()
    positions[3, 1] = bad
    with pytest.raises(ValueError, match=r"positions contain NaN or Inf at vertices 3$"):
        tangent_frames(positions, plus_z(4), np.zeros((4, 2)), faces, mode=mode)


@pytest.mark.parametrize("mode", MODES)
def test_non_finite_uvs_raise_value_error_naming_the_vertices(mode: str) -> None:
    positions, faces = unit_quad()
    uvs = positions[:, :2].copy()
    uvs[[0, 2], 0] = np.nan
    with pytest.raises(ValueError, match=r"uvs contain NaN or Inf at vertices 0, 2$"):
        tangent_frames(positions, plus_z(4), uvs, faces, mode=mode)


def test_face_index_out_of_range_raises_value_error() -> None:
    positions, faces = unit_quad()
    with pytest.raises(ValueError, match="outside the 4 vertices"):
        tangent_frames(positions, plus_z(4), positions[:, :2], faces + 1)


def test_mismatched_channel_lengths_raise_value_error() -> None:
    positions, faces = unit_quad()
    with pytest.raises(ValueError, match="uvs has 3 rows"):
        tangent_frames(positions, plus_z(4), np.zeros((3, 2)), faces)


def test_unknown_mode_raises_value_error_listing_the_modes() -> None:
    positions, faces = unit_quad()
    with pytest.raises(ValueError, match="'xna', 'mikktspace'"):
        tangent_frames(positions, plus_z(4), positions[:, :2], faces, mode="lengyel")


# --- generated normals -------------------------------------------------------------------------


def test_generated_normal_of_a_clockwise_triangle_faces_the_viewer() -> None:
    # Seen from +z, (0,0,0) -> (0,1,0) -> (1,0,0) runs clockwise: XNA's front face.
    normals = generate_normals([[0, 0, 0], [0, 1, 0], [1, 0, 0]], [[0, 1, 2]])
    np.testing.assert_allclose(normals, np.tile([0, 0, 1], (3, 1)))
    assert normals.dtype == np.float32


def test_generated_normals_match_the_analytic_torus_normals() -> None:
    positions, analytic, uvs, faces = torus_mesh(64)
    normals = generate_normals(positions, faces).astype(np.float64)
    error = np.degrees(np.arccos(np.clip(np.sum(normals * analytic, axis=1), -1, 1)))
    assert error.max() < 8.0  # the unwelded seams are one-sided
    interior = (uvs[:, 0] > 0) & (uvs[:, 0] < 1) & (uvs[:, 1] > 0) & (uvs[:, 1] < 1)
    assert error[interior].max() < 1.0


def test_generated_normals_fall_back_for_unreferenced_and_cancelling_vertices() -> None:
    positions = [[0, 0, 0], [0, 1, 0], [1, 0, 0], [9, 9, 9]]
    # The same triangle with both windings: its normals cancel at every vertex.
    normals = generate_normals(positions, [[0, 1, 2], [0, 2, 1]])
    np.testing.assert_array_equal(normals, np.tile([0, 0, 1], (4, 1)))


def test_xna_frames_record_their_source_and_faces_as_the_identity() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    frames: TangentFrames = tangent_frames(positions, normals, uvs, faces)
    np.testing.assert_array_equal(frames.source, np.arange(len(positions)))
    np.testing.assert_array_equal(frames.faces, faces)
    tangents, _ = corner_frames(frames)
    np.testing.assert_array_equal(tangents, frames.tangents[faces.ravel()])
