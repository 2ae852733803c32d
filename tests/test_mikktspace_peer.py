"""MikkTSpace mode against the reference C: pymikktspace 0.3.0, which bundles mmikk/MikkTSpace
v1.0's mikktspace.c (`make setup` builds it; see the Makefile).

The reference gets each mesh de-indexed (one vertex per face corner, as its header asks: it
writes one frame per corner and must not be run through an existing index buffer), in float32,
with the winding reversed to its counter-clockwise convention. Both sides see the same float32
values. On every corner where this mode gives its regular frame (not a fallback: the reference
has a zero or arbitrary tangent there, research notes §1b), the tangents must agree within
0.01 degrees and the handedness exactly. Skipped with a reason when pymikktspace is missing,
a failure under FXCOMPAT_REQUIRE_GL=1 (which `make test` sets, and installs the peer for).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from types import ModuleType
from typing import Any

import numpy as np
import pytest

from fxcompat.content import tangent_frames, uv_sphere
from tests.tangent_cases import (
    F64,
    Mesh,
    angle_in_normal_plane,
    arrays_of,
    bumpy_mesh,
    cone_fan,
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

TOLERANCE_DEGREES = 0.01


@pytest.fixture(scope="module")
def peer() -> ModuleType:
    try:
        import mikktspace  # type: ignore[import-not-found]
    except ImportError as exc:
        message = f"pymikktspace (the reference MikkTSpace C) is not importable: {exc}"
        if os.environ.get("FXCOMPAT_REQUIRE_GL") == "1":
            pytest.fail(f"{message}, although FXCOMPAT_REQUIRE_GL=1 (make setup builds it)")
        pytest.skip(f"{message}; `make setup` builds it")
    module: ModuleType = mikktspace
    return module


def reference_frames(peer: ModuleType, mesh: Mesh) -> tuple[F64, F64]:
    """(3m, 3) tangents and (3m,) signs of the reference, per corner of `mesh`'s faces."""
    positions, normals, uvs, faces = mesh
    corners = faces[:, ::-1].ravel()  # counter-clockwise, as the reference expects

    def flat(values: F64) -> Any:
        return np.ascontiguousarray(values[corners], dtype=np.float32).ravel()

    out = peer.gen_default(range(len(corners)), flat(positions), flat(normals), flat(uvs))
    assert out is not None, "genTangSpaceDefault failed"
    frames = np.frombuffer(out, dtype=np.float32).reshape(len(faces), 3, 4)[:, ::-1]
    frames = frames.reshape(-1, 4).astype(np.float64)
    return frames[:, :3], frames[:, 3]


def as_float32(mesh: Mesh) -> Mesh:
    """The mesh's values rounded to float32 (what both sides compute from), unit normals."""
    positions, normals, uvs, faces = mesh
    normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)

    def f32(values: F64) -> F64:
        return values.astype(np.float32).astype(np.float64)

    return f32(positions), f32(normals), f32(uvs), faces


def compare(peer: ModuleType, mesh: Mesh) -> tuple[F64, float]:
    """Per-corner angle errors (degrees) where this mode's frame is regular, after checking the
    handedness there; and the share of corners compared."""
    mesh = as_float32(mesh)
    frames = tangent_frames(*mesh, mode="mikktspace")
    tangents, signs = corner_frames(frames)
    theirs, their_signs = reference_frames(peer, mesh)
    regular = ~frames.fallback[frames.faces.ravel()]
    normals = mesh[1][mesh[3].ravel()]
    error = angle_in_normal_plane(tangents[regular], theirs[regular], normals[regular])
    np.testing.assert_array_equal(signs[regular], their_signs[regular])
    return error, float(regular.mean())


def bow_tie() -> Mesh:
    positions = np.array([[0.0, 0, 0], [1, 1, 0], [1, -1, 0], [-1, -1, 0], [-1, 1, 0]])
    uvs = np.array([[0.5, 0.5], [1, 0], [1, 1], [0, 0], [0, 1]])
    return positions, plus_z(5), uvs, np.array([[0, 1, 2], [0, 3, 4]])


def with_fin() -> Mesh:
    """bumpy_mesh with two extra triangles on one interior edge (four sides to that edge)."""
    positions, normals, uvs, faces = bumpy_mesh(9, 7)
    a, b = faces[30][:2]
    top = len(positions)
    return (
        np.vstack([positions, [[0.5, 0.5, 0.8]]]),
        np.vstack([normals, [[0.0, 0.0, 1.0]]]),
        np.vstack([uvs, [[0.3, 0.9]]]),
        np.vstack([faces, [[a, b, top], [b, a, top]]]),
    )


def with_degenerate_and_zero_uv() -> Mesh:
    """bumpy_mesh with one zero-UV-area triangle and one coincident-position triangle."""
    positions, normals, uvs, faces = bumpy_mesh(9, 7)
    uvs = uvs.copy()
    corners = faces[10]
    uvs[corners[1:]] = uvs[corners[0]]
    return (
        np.vstack([positions, positions[20]]),
        np.vstack([normals, normals[20]]),
        np.vstack([uvs, uvs[20] + 0.01]),
        np.vstack([faces, [[20, len(positions), 21]]]),
    )


def soup(mesh: Mesh) -> Mesh:
    positions, normals, uvs, faces = mesh
    corners = faces.ravel()
    return (
        positions[corners],
        normals[corners],
        uvs[corners],
        np.arange(corners.size).reshape(-1, 3),
    )


def permuted(mesh: Mesh) -> Mesh:
    positions, normals, uvs, faces = mesh
    rng = np.random.default_rng(11)
    shift = rng.integers(0, 3, len(faces))
    faces = np.stack([np.roll(f, s) for f, s in zip(faces, shift, strict=True)])
    return positions, normals, uvs, faces[rng.permutation(len(faces))]


def sliver_attached() -> Mesh:
    positions, faces = unit_quad()
    return (
        np.vstack([positions, [[2.0, 0.0, 0.0]]]),
        plus_z(5),
        np.vstack([positions[:, :2], [[2.0, 0.5]]]),
        np.vstack([faces, [[0, 1, 4]]]),
    )


def tilted_normals() -> Mesh:
    # Normals far from the face normals, so the projections onto the normal plane matter.
    positions, faces = grid(np.linspace(0, 1, 4), np.linspace(0, 1, 4))
    rng = np.random.default_rng(2)
    normals = plus_z(len(positions)) + rng.uniform(-0.8, 0.8, positions.shape)
    return positions, normals, positions[:, :2] * [1.0, -2.0] + positions[:, 1:2] * 0.7, faces


MESHES: dict[str, Callable[[], Mesh]] = {
    "torus": lambda: torus_mesh(16),
    "sphere": lambda: arrays_of(uv_sphere(16, 8)),
    "jittered-torus": lambda: jittered_torus(16),
    "bumpy": lambda: bumpy_mesh(9, 7),
    "tilted-normals": tilted_normals,
    "mirror-shared": mirrored_sheet,
    "triangle-soup": lambda: soup(bumpy_mesh(9, 7)),
    "permuted": lambda: permuted(bumpy_mesh(9, 7)),
    "degenerate-and-zero-uv": with_degenerate_and_zero_uv,
    "non-manifold-edge": with_fin,
    "bow-tie": bow_tie,
    "sliver-attached": sliver_attached,
    "welded-pole-16": welded_pole_sphere,
    "cone-fan-sub-groups": cone_fan,
}


@pytest.mark.parametrize("name", MESHES)
def test_regular_frames_agree_with_the_reference_c(peer: ModuleType, name: str) -> None:
    error, compared = compare(peer, MESHES[name]())
    assert error.max() <= TOLERANCE_DEGREES, f"{name}: {error.max():.3g} degrees"
    # All corners but the sliver's sharp one, the coincident copy's and the isolated fin's.
    assert compared >= 0.85, f"{name}: only {compared:.0%} of the corners have regular frames"


def test_fallbacks_are_where_the_reference_has_no_usable_frame(peer: ModuleType) -> None:
    # Zero UV area: the reference keeps its default (1, 0, 0) with sign -1, not orthogonal to
    # the normal in general; this mode gives N x X with w = +1.
    positions, faces = unit_quad()
    mesh = as_float32((positions, plus_z(4), np.full((4, 2), 0.25), faces))
    theirs, their_signs = reference_frames(peer, mesh)
    np.testing.assert_array_equal(theirs, np.tile([1.0, 0.0, 0.0], (6, 1)))
    assert np.all(their_signs == -1.0)
    assert tangent_frames(*mesh, mode="mikktspace").fallback.all()


def with_far_triangle(mesh: Mesh) -> Mesh:
    """`mesh` and one more triangle far away, last: the reference's edge pairing leaves the
    last run of its sorted edges unsorted (BuildNeighborsFast sorts a run when the next one
    starts), so its result on the last vertex's edges depends on its quicksort's incidental
    order; a lone triangle at the end takes that run."""
    positions, normals, uvs, faces = mesh
    n = len(positions)
    return (
        np.vstack([positions, [[99.0, 99.0, 99.0], [100.0, 99.0, 99.0], [99.0, 100.0, 99.0]]]),
        np.vstack([normals, np.tile([0.0, 0.0, 1.0], (3, 1))]),
        np.vstack([uvs, [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]]),
        np.vstack([faces, [[n, n + 1, n + 2]]]),
    )


def test_random_messy_meshes_agree_with_the_reference_c(peer: ModuleType) -> None:
    # Meshes with zero-UV triangles are left out: the reference gives such a triangle the
    # handedness of whichever group reaches it first (an order dependency this mode replaces
    # by a majority vote). Corners where the reference has no frame (zero tangent: it rounds
    # a corner angle under about 0.014 degrees to 0 in float32) are not compared. Over 3,000
    # such meshes (1,697 kept, 100,126 corners) the median difference was 1.5e-6 degrees,
    # 99.96 % were within 0.01 and all within 0.053: the few above 0.01 are groups whose sum
    # nearly cancels or that hold a sliver, where the reference's float32 rounding of the
    # weights moves its direction.
    errors = []
    for seed in range(300):
        mesh = as_float32(with_far_triangle(messy_mesh(seed)))
        frames = tangent_frames(*mesh, mode="mikktspace")
        if frames.report["zero_uv_area_triangles"]:
            continue
        normals, faces = mesh[1], mesh[3]
        tangents, signs = corner_frames(frames)
        theirs, their_signs = reference_frames(peer, mesh)
        used = ~frames.fallback[faces.ravel()] & (np.linalg.norm(theirs, axis=1) > 0.5)
        np.testing.assert_array_equal(signs[used], their_signs[used])
        errors.append(
            angle_in_normal_plane(tangents[used], theirs[used], normals[faces.ravel()][used])
        )
    error = np.concatenate(errors)
    assert len(errors) > 120 and error.size > 5000
    assert error.max() < 0.1
    assert np.mean(error <= TOLERANCE_DEGREES) > 0.999
