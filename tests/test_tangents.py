"""Tangent frames (XNA mode) and generated normals against analytic frames, a plain-Python
reference of the XNA loop, and the hard cases of the research notes (degenerate UVs, broken
normals, mirrored seams, welded poles, extreme scales, NaN input)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray

from fxcompat.content import MeshData, tangent_frames, tol, torus, uv_sphere
from fxcompat.content.tangents import TangentFrames, generate_normals

F64 = NDArray[np.float64]


# --- helpers -----------------------------------------------------------------------------------


def angle_in_normal_plane(a: F64, b: F64, normals: F64) -> F64:
    """Degrees between a and b after projecting both onto the plane normal to `normals`."""
    n = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    a = a - n * np.sum(a * n, axis=1, keepdims=True)
    b = b - n * np.sum(b * n, axis=1, keepdims=True)
    a = a / np.linalg.norm(a, axis=1, keepdims=True)
    b = b / np.linalg.norm(b, axis=1, keepdims=True)
    angle: F64 = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1))
    return np.degrees(angle)


def assert_valid_frames(frames: TangentFrames) -> None:
    """Finite, unit, orthogonal to the normal used, B = w N x T, w in {-1, +1}."""
    t = frames.tangents.astype(np.float64)
    b = frames.binormals.astype(np.float64)
    n = frames.normals.astype(np.float64)
    for name, values in (("tangents", t), ("binormals", b), ("normals", n)):
        assert np.isfinite(values).all(), name
        np.testing.assert_allclose(np.linalg.norm(values, axis=1), 1.0, atol=tol.unit_length)
    assert np.abs(np.sum(t * n, axis=1)).max() < 1e-6
    assert np.abs(np.sum(b * n, axis=1)).max() < 1e-6
    assert set(np.unique(frames.handedness).tolist()) <= {-1.0, 1.0}
    np.testing.assert_allclose(b, frames.handedness[:, None] * np.cross(n, t), atol=1e-6)


def grid(xs: F64, ys: F64) -> tuple[F64, NDArray[np.int64]]:
    """Vertices of the z = 0 grid over xs x ys (row-major in y) and clockwise-front faces
    facing +z: (p2 - p0) x (p1 - p0) points along +z."""
    x, y = np.meshgrid(xs, ys)
    positions = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    index = np.arange(x.size).reshape(x.shape)
    a, b = index[:-1, :-1].ravel(), index[:-1, 1:].ravel()
    c, d = index[1:, 1:].ravel(), index[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, c, b], 1), np.stack([a, d, c], 1)])
    return positions, faces


def unit_quad() -> tuple[F64, NDArray[np.int64]]:
    return grid(np.array([0.0, 1.0]), np.array([0.0, 1.0]))


def plus_z(count: int) -> F64:
    return np.tile([0.0, 0.0, 1.0], (count, 1))


def arrays_of(mesh: MeshData) -> tuple[F64, F64, F64, NDArray[np.int64]]:
    """float64 positions, normals, uvs and int64 faces of a primitive (which has all of them)."""
    assert mesh.normals is not None and mesh.uvs is not None
    return (
        mesh.positions.astype(np.float64),
        mesh.normals.astype(np.float64),
        mesh.uvs.astype(np.float64),
        mesh.faces.astype(np.int64),
    )


def torus_errors(segments: int) -> dict[str, F64]:
    """Angle errors (degrees) of tangents and binormals on the torus grid, by region."""
    positions, normals, uvs, faces = arrays_of(torus(segments=segments, rings=segments // 2))
    frames = tangent_frames(positions, normals, uvs, faces)
    u, v = uvs[:, 0], uvs[:, 1]
    theta, phi = 2 * np.pi * u, 2 * np.pi * v
    tangent = np.stack([-np.sin(theta), np.cos(theta), np.zeros_like(u)], axis=1)
    binormal = np.stack(
        [-np.sin(phi) * np.cos(theta), -np.sin(phi) * np.sin(theta), np.cos(phi)], 1
    )
    interior = (u > 0) & (u < 1) & (v > 0) & (v < 1)
    u_seam = ((u == 0) | (u == 1)) & (v > 0) & (v < 1)
    e_t = angle_in_normal_plane(frames.tangents.astype(np.float64), tangent, normals)
    e_b = angle_in_normal_plane(frames.binormals.astype(np.float64), binormal, normals)
    return {
        "tangent": e_t[interior],
        "binormal": e_b[interior],
        "tangent_seam": e_t[u_seam],
        "handedness": frames.handedness,
    }


# --- accuracy on analytic surfaces -------------------------------------------------------------


def test_torus_64x32_interior_tangents_and_binormals_within_a_tenth_of_a_degree() -> None:
    errors = torus_errors(64)
    assert errors["tangent"].max() < 0.1
    assert errors["binormal"].max() < 0.1
    assert errors["tangent"].mean() < 0.05
    assert np.all(errors["handedness"] == 1.0)


def test_torus_interior_error_converges_at_second_order() -> None:
    ratio = torus_errors(32)["tangent"].max() / torus_errors(64)["tangent"].max()
    assert 3.5 < ratio < 4.5


def test_torus_unwelded_seam_error_is_half_a_column_angle() -> None:
    # One-sided stencil at the duplicated u = 0/1 column: exactly 180/N degrees.
    seam = torus_errors(64)["tangent_seam"]
    assert seam.max() <= 180.0 / 64 * (1 + 1e-3)


def test_sphere_frames_have_negative_handedness_with_d3d_uvs() -> None:
    # u east, v south (D3D v grows down the texture): T x B = -N, so w = -1, with no fallback
    # at the per-column pole vertices.
    positions, normals, uvs, faces = arrays_of(uv_sphere(32, 16))
    frames = tangent_frames(positions, normals, uvs, faces)
    assert_valid_frames(frames)
    assert np.all(frames.handedness == -1.0)
    assert not frames.fallback.any()
    u, v = uvs[:, 0], uvs[:, 1]
    east = np.stack([-np.sin(2 * np.pi * u), np.cos(2 * np.pi * u), np.zeros_like(u)], axis=1)
    body = (v > 0.2) & (v < 0.8) & (u > 0) & (u < 1)
    error = angle_in_normal_plane(frames.tangents.astype(np.float64), east, normals)
    assert error[body].max() < 1.0


# --- handedness --------------------------------------------------------------------------------


def test_quad_with_uv_equal_to_xy_has_positive_handedness() -> None:
    positions, faces = unit_quad()
    frames = tangent_frames(positions, plus_z(4), positions[:, :2], faces)
    np.testing.assert_allclose(frames.tangents, np.tile([1, 0, 0], (4, 1)), atol=1e-7)
    np.testing.assert_allclose(frames.binormals, np.tile([0, 1, 0], (4, 1)), atol=1e-7)
    assert np.all(frames.handedness == 1.0)


def test_quad_with_mirrored_u_has_negative_handedness() -> None:
    positions, faces = unit_quad()
    uvs = np.stack([1.0 - positions[:, 0], positions[:, 1]], axis=1)
    frames = tangent_frames(positions, plus_z(4), uvs, faces)
    np.testing.assert_allclose(frames.tangents, np.tile([-1, 0, 0], (4, 1)), atol=1e-7)
    np.testing.assert_allclose(frames.binormals, np.tile([0, 1, 0], (4, 1)), atol=1e-7)
    assert np.all(frames.handedness == -1.0)


# --- plain-Python reference of the XNA loop ----------------------------------------------------


def xna_reference(
    positions: F64, normals: F64, uvs: F64, faces: NDArray[np.int64]
) -> tuple[list[list[float]], list[list[float]], list[float]]:
    """CalculateTangentFrames written as per-triangle and per-vertex loops over Python floats."""
    count = len(positions)
    tan1 = [[0.0, 0.0, 0.0] for _ in range(count)]
    tan2 = [[0.0, 0.0, 0.0] for _ in range(count)]
    for i1, i2, i3 in faces.tolist():
        v1, v2, v3 = (positions[i].tolist() for i in (i1, i2, i3))
        w1, w2, w3 = (uvs[i].tolist() for i in (i1, i2, i3))
        e1 = [v2[k] - v1[k] for k in range(3)]
        e2 = [v3[k] - v1[k] for k in range(3)]
        s1, s2 = w2[0] - w1[0], w3[0] - w1[0]
        t1, t2 = w2[1] - w1[1], w3[1] - w1[1]
        det = s1 * t2 - s2 * t1
        if det == 0.0:
            continue
        r = 1.0 / det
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
        length = math.sqrt(sum(c * c for c in normals[i].tolist()))
        n = [c / length for c in normals[i].tolist()]
        t = tan1[i]
        n_dot_t = sum(n[k] * t[k] for k in range(3))
        gs = [t[k] - n[k] * n_dot_t for k in range(3)]
        gs_length = math.sqrt(sum(c * c for c in gs))
        tangent = [c / gs_length for c in gs]
        w = -1.0 if sum(a * b for a, b in zip(cross(n, t), tan2[i], strict=True)) < 0 else 1.0
        tangents.append(tangent)
        binormals.append([w * c for c in cross(n, tangent)])
        signs.append(w)
    return tangents, binormals, signs


def bumpy_mesh() -> tuple[F64, F64, F64, NDArray[np.int64]]:
    """A jittered, bumped 6 x 5 grid with jittered UVs and tilted normals (no degeneracies)."""
    rng = np.random.default_rng(7)
    positions, faces = grid(np.linspace(0, 2, 6), np.linspace(0, 1.5, 5))
    positions += rng.uniform(-0.05, 0.05, positions.shape)
    positions[:, 2] = 0.2 * np.sin(3 * positions[:, 0]) * np.cos(2 * positions[:, 1])
    uvs = positions[:, :2] * [0.5, 0.7] + rng.uniform(-0.01, 0.01, (len(positions), 2))
    normals = plus_z(len(positions)) + rng.uniform(-0.3, 0.3, positions.shape)
    normals *= rng.uniform(0.5, 2.0, (len(positions), 1))  # not unit: both must renormalize
    return positions, normals, uvs, faces


def test_vectorized_frames_match_plain_python_reference_loop() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    frames = tangent_frames(positions, normals, uvs, faces)
    tangents, binormals, signs = xna_reference(positions, normals, uvs, faces)
    assert not frames.fallback.any()
    np.testing.assert_allclose(frames.tangents, tangents, atol=2e-7)
    np.testing.assert_allclose(frames.binormals, binormals, atol=2e-7)
    np.testing.assert_array_equal(frames.handedness, signs)


def test_frames_do_not_depend_on_face_order_corner_rotation_or_winding() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base = tangent_frames(positions, normals, uvs, faces)
    rng = np.random.default_rng(3)
    shuffled = faces[rng.permutation(len(faces))]
    shift = rng.integers(0, 3, len(faces))
    rotated = np.stack([np.roll(f, s) for f, s in zip(shuffled, shift, strict=True)])
    for variant in (shuffled, rotated, rotated[:, ::-1]):
        frames = tangent_frames(positions, normals, uvs, variant)
        np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-6)
        np.testing.assert_allclose(frames.binormals, base.binormals, atol=1e-6)
        np.testing.assert_array_equal(frames.handedness, base.handedness)


# --- hard cases --------------------------------------------------------------------------------


def test_zero_uv_area_gives_fallback_n_cross_x_with_positive_handedness() -> None:
    positions, faces = unit_quad()
    frames = tangent_frames(positions, plus_z(4), np.full((4, 2), 0.25), faces)
    assert_valid_frames(frames)
    assert frames.fallback.all()
    assert not frames.cancelled.any()
    np.testing.assert_allclose(frames.tangents, np.tile([0, 1, 0], (4, 1)))  # (+Z) x X
    np.testing.assert_allclose(frames.binormals, np.tile([-1, 0, 0], (4, 1)))  # N x T
    assert np.all(frames.handedness == 1.0)


def test_zero_uv_area_with_normal_along_x_falls_back_to_n_cross_y() -> None:
    positions, faces = unit_quad()
    normals = np.tile([1.0, 0.0, 0.0], (4, 1))
    frames = tangent_frames(positions, normals, np.zeros((4, 2)), faces)
    assert_valid_frames(frames)
    np.testing.assert_allclose(frames.tangents, np.tile([0, 0, 1], (4, 1)))  # X x Y
    np.testing.assert_allclose(frames.binormals, np.tile([0, -1, 0], (4, 1)))


def test_collinear_uvs_give_the_fallback_frame() -> None:
    positions, faces = unit_quad()
    uvs = np.stack([positions[:, 0], np.full(4, 0.5)], axis=1)  # v constant: det = 0
    frames = tangent_frames(positions, plus_z(4), uvs, faces)
    assert_valid_frames(frames)
    assert frames.fallback.all()


def test_tangent_parallel_to_normal_falls_back_instead_of_nan() -> None:
    # N = +X on an XY quad with uv = xy: dP/du = X is along N, where XNA normalizes zero.
    positions, faces = unit_quad()
    normals = np.tile([1.0, 0.0, 0.0], (4, 1))
    frames = tangent_frames(positions, normals, positions[:, :2], faces)
    assert_valid_frames(frames)
    assert frames.fallback.all()
    np.testing.assert_allclose(frames.tangents, np.tile([0, 0, 1], (4, 1)))
    assert np.all(frames.handedness == 1.0)


@pytest.mark.parametrize("bad_normal", [(0.0, 0.0, 0.0), (np.nan, 0.0, 1.0), (np.inf, 1.0, 0.0)])
def test_zero_or_non_finite_normal_is_replaced_by_the_face_normal(
    bad_normal: tuple[float, float, float],
) -> None:
    positions, faces = unit_quad()
    normals = plus_z(4)
    normals[2] = bad_normal
    frames = tangent_frames(positions, normals, positions[:, :2], faces)
    assert_valid_frames(frames)
    np.testing.assert_allclose(frames.normals[2], [0, 0, 1])  # the quad's own face normal
    np.testing.assert_allclose(frames.tangents[2], [1, 0, 0], atol=1e-7)


def test_non_unit_normals_are_renormalized() -> None:
    positions, faces = unit_quad()
    tilted = np.tile([0.3, 0.0, 1.0], (4, 1))
    unit = tangent_frames(positions, tilted / np.linalg.norm(tilted[0]), positions[:, :2], faces)
    long = tangent_frames(positions, 5.0 * tilted, positions[:, :2], faces)
    assert_valid_frames(long)
    np.testing.assert_allclose(long.tangents, unit.tangents, atol=1e-7)
    np.testing.assert_allclose(long.normals, unit.normals, atol=1e-7)


def test_unreferenced_vertex_gets_the_fallback_frame_not_zeros() -> None:
    positions, faces = unit_quad()
    positions = np.vstack([positions, [[5.0, 5.0, 5.0], [6.0, 6.0, 6.0]]])
    normals = np.vstack([plus_z(4), [[0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]])
    uvs = np.vstack([positions[:4, :2], [[0.0, 0.0], [0.0, 0.0]]])
    frames = tangent_frames(positions, normals, uvs, faces)
    assert_valid_frames(frames)
    assert frames.fallback.tolist() == [False] * 4 + [True, True]
    np.testing.assert_allclose(frames.tangents[4], [0, 0, -1])  # (+Y) x X
    np.testing.assert_allclose(frames.normals[5], [0, 0, 1])  # no face: the fixed fallback
    np.testing.assert_allclose(frames.tangents[5], [0, 1, 0])


def test_sliver_triangle_isolated_and_attached_stays_finite() -> None:
    sliver = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    uvs = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]])
    alone = tangent_frames(sliver, plus_z(3), uvs, np.array([[0, 1, 2]]))
    assert_valid_frames(alone)
    positions, faces = unit_quad()
    extra = np.vstack([positions, [[2.0, 0.0, 0.0]]])
    extra_uv = np.vstack([positions[:, :2], [[2.0, 0.5]]])
    with_sliver = np.vstack([faces, [[0, 1, 4]]])  # vertices 0, 1 and 4 are collinear
    attached = tangent_frames(extra, plus_z(5), extra_uv, with_sliver)
    without = tangent_frames(positions, plus_z(4), positions[:, :2], faces)
    assert_valid_frames(attached)
    untouched = [2, 3]
    np.testing.assert_allclose(attached.tangents[untouched], without.tangents[untouched])


def test_coincident_position_triangle_stays_finite() -> None:
    # XNA adds the remaining edge's (P2 - P0) / (u2 - u0)-like vector: biased but defined.
    positions, faces = grid(np.linspace(0, 1, 3), np.linspace(0, 1, 3))
    positions = np.vstack([positions, positions[4]])  # a copy of the centre vertex
    uvs = np.vstack([positions[:9, :2], [[0.6, 0.4]]])
    faces = np.vstack([faces, [[4, 9, 5]]])
    frames = tangent_frames(positions, plus_z(10), uvs, faces)
    assert_valid_frames(frames)


def test_mirror_seam_shared_by_both_halves_is_flagged_cancelled() -> None:
    positions, faces = grid(np.linspace(-1, 1, 5), np.linspace(0, 1, 3))
    uvs = np.stack([np.abs(positions[:, 0]), positions[:, 1]], axis=1)  # u = |x|
    frames = tangent_frames(positions, plus_z(len(positions)), uvs, faces)
    assert_valid_frames(frames)
    seam = positions[:, 0] == 0
    np.testing.assert_array_equal(frames.cancelled, seam)
    # The middle seam vertex sees three triangles per side: the sums cancel exactly.
    assert frames.fallback[seam].tolist() == [False, True, False]
    left, right = positions[:, 0] < 0, positions[:, 0] > 0
    assert np.all(frames.handedness[left] == -1.0)
    assert np.all(frames.handedness[right] == 1.0)
    np.testing.assert_allclose(frames.tangents[left], np.tile([-1, 0, 0], (left.sum(), 1)))


def test_mirror_seam_split_into_two_vertices_has_no_cancellation() -> None:
    positions, faces = grid(np.linspace(-1, 1, 5), np.linspace(0, 1, 3))
    seam = np.flatnonzero(positions[:, 0] == 0)
    copies = len(positions) + np.arange(len(seam))
    left_faces = positions[faces, 0].max(axis=1) <= 0
    remap = np.arange(len(positions) + len(seam))
    remap[seam] = copies
    faces = np.where(left_faces[:, None], remap[faces], faces)
    positions = np.vstack([positions, positions[seam]])
    uvs = np.stack([np.abs(positions[:, 0]), positions[:, 1]], axis=1)
    frames = tangent_frames(positions, plus_z(len(positions)), uvs, faces)
    assert_valid_frames(frames)
    assert not frames.cancelled.any() and not frames.fallback.any()
    assert np.all(frames.handedness[copies] == -1.0)
    assert np.all(frames.handedness[seam] == 1.0)


def welded_pole_sphere(scale: float) -> tuple[F64, F64, F64, NDArray[np.int64]]:
    """uv_sphere(16, 8) with all north-pole corners welded into vertex 0 at u = 0.5."""
    positions, normals, uvs, faces = arrays_of(uv_sphere(16, 8))
    faces[faces < 16] = 0
    uvs[0] = (0.5, 0.0)
    return positions * scale, normals, uvs, faces


def test_welded_pole_cancels_to_the_fallback_independent_of_scale() -> None:
    base = tangent_frames(*welded_pole_sphere(1.0))
    assert_valid_frames(base)
    assert base.fallback[0] and base.cancelled[0]
    for scale in (1e-6, 1e6):
        frames = tangent_frames(*welded_pole_sphere(scale))
        np.testing.assert_array_equal(frames.fallback, base.fallback)
        np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-6)
        np.testing.assert_array_equal(frames.handedness, base.handedness)


@pytest.mark.parametrize("scale", [1e-25, 1e-6, 1e6, 1e20])
def test_uniform_position_scale_does_not_change_frames(scale: float) -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base = tangent_frames(positions, normals, uvs, faces)
    scaled = (positions * scale).astype(np.float32)  # float32 input, as MeshData holds
    frames = tangent_frames(scaled, normals, uvs, faces)
    np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-5)
    np.testing.assert_array_equal(frames.handedness, base.handedness)


def test_uv_scale_and_offset_do_not_change_frames() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base = tangent_frames(positions, normals, uvs, faces)
    for changed in (uvs * 1e-6, uvs + 1e6):
        frames = tangent_frames(positions, normals, changed, faces)
        np.testing.assert_allclose(frames.tangents, base.tangents, atol=1e-6)
        np.testing.assert_array_equal(frames.handedness, base.handedness)


# --- errors ------------------------------------------------------------------------------------


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_position_raises_value_error_naming_the_vertex(bad: float) -> None:
    positions, faces = unit_quad()
    positions[3, 1] = bad
    with pytest.raises(ValueError, match=r"positions contain NaN or Inf at vertices 3$"):
        tangent_frames(positions, plus_z(4), np.zeros((4, 2)), faces)


def test_non_finite_uvs_raise_value_error_naming_the_vertices() -> None:
    positions, faces = unit_quad()
    uvs = positions[:, :2].copy()
    uvs[[0, 2], 0] = np.nan
    with pytest.raises(ValueError, match=r"uvs contain NaN or Inf at vertices 0, 2$"):
        tangent_frames(positions, plus_z(4), uvs, faces)


def test_face_index_out_of_range_raises_value_error() -> None:
    positions, faces = unit_quad()
    with pytest.raises(ValueError, match="outside the 4 vertices"):
        tangent_frames(positions, plus_z(4), positions[:, :2], faces + 1)


def test_mismatched_channel_lengths_raise_value_error() -> None:
    positions, faces = unit_quad()
    with pytest.raises(ValueError, match="uvs has 3 rows"):
        tangent_frames(positions, plus_z(4), np.zeros((3, 2)), faces)


def test_mikktspace_mode_is_not_implemented_yet() -> None:
    positions, faces = unit_quad()
    with pytest.raises(ValueError, match="not implemented yet"):
        tangent_frames(positions, plus_z(4), positions[:, :2], faces, mode="mikktspace")


# --- generated normals -------------------------------------------------------------------------


def test_generated_normal_of_a_clockwise_triangle_faces_the_viewer() -> None:
    # Seen from +z, (0,0,0) -> (0,1,0) -> (1,0,0) runs clockwise: XNA's front face.
    normals = generate_normals([[0, 0, 0], [0, 1, 0], [1, 0, 0]], [[0, 1, 2]])
    np.testing.assert_allclose(normals, np.tile([0, 0, 1], (3, 1)))
    assert normals.dtype == np.float32


def test_generated_normals_match_the_analytic_torus_normals() -> None:
    positions, analytic, uvs, faces = arrays_of(torus(segments=64, rings=32))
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
