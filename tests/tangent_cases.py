"""Meshes and checks shared by the tangent-frame tests (XNA and MikkTSpace modes, and the
comparison with the reference MikkTSpace C): small grids, a jittered bumpy sheet, the analytic
torus and sphere with their exact frames, a jittered torus, and the validity checks every
frame must pass."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from fxcompat.content import MeshData, tol, torus, uv_sphere
from fxcompat.content.tangents import TangentFrames

F64 = NDArray[np.float64]
Faces = NDArray[np.int64]
Mesh = tuple[F64, F64, F64, Faces]  # positions, normals, uvs, clockwise-front faces

MODES = ("xna", "mikktspace")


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
    """Finite, unit, orthogonal to the normal used, B = w N x T, w in {-1, +1}, and the
    remap consistent (source[:n] is the identity, faces index the output vertices)."""
    t = frames.tangents.astype(np.float64)
    b = frames.binormals.astype(np.float64)
    n = frames.normals.astype(np.float64)
    for name, values in (("tangents", t), ("binormals", b), ("normals", n)):
        assert np.isfinite(values).all(), name
        np.testing.assert_allclose(np.linalg.norm(values, axis=1), 1.0, atol=tol.unit_length)
    assert np.abs(np.sum(t * n, axis=1)).max(initial=0.0) < 1e-6
    assert np.abs(np.sum(b * n, axis=1)).max(initial=0.0) < 1e-6
    assert set(np.unique(frames.handedness).tolist()) <= {-1.0, 1.0}
    np.testing.assert_allclose(b, frames.handedness[:, None] * np.cross(n, t), atol=1e-6)
    assert len(frames.source) == len(t) and frames.faces.max(initial=0) < len(t)


def corner_frames(frames: TangentFrames) -> tuple[F64, F64]:
    """(3m, 3) tangents and (3m,) handedness per face corner (corner j of face f: 3f + j)."""
    corners = frames.faces.ravel()
    return frames.tangents[corners].astype(np.float64), frames.handedness[corners].astype(float)


def grid(xs: F64, ys: F64) -> tuple[F64, Faces]:
    """Vertices of the z = 0 grid over xs x ys (row-major in y) and clockwise-front faces
    facing +z: (p2 - p0) x (p1 - p0) points along +z."""
    x, y = np.meshgrid(xs, ys)
    positions = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    index = np.arange(x.size).reshape(x.shape)
    a, b = index[:-1, :-1].ravel(), index[:-1, 1:].ravel()
    c, d = index[1:, 1:].ravel(), index[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, c, b], 1), np.stack([a, d, c], 1)])
    return positions, faces


def unit_quad() -> tuple[F64, Faces]:
    return grid(np.array([0.0, 1.0]), np.array([0.0, 1.0]))


def plus_z(count: int) -> F64:
    return np.tile([0.0, 0.0, 1.0], (count, 1))


def arrays_of(mesh: MeshData) -> Mesh:
    """float64 positions, normals, uvs and int64 faces of a primitive (which has all of them)."""
    assert mesh.normals is not None and mesh.uvs is not None
    return (
        mesh.positions.astype(np.float64),
        mesh.normals.astype(np.float64),
        mesh.uvs.astype(np.float64),
        mesh.faces.astype(np.int64),
    )


def bumpy_mesh(columns: int = 6, rows: int = 5, seed: int = 7) -> Mesh:
    """A jittered, bumped grid with jittered UVs and tilted non-unit normals (no degeneracy)."""
    rng = np.random.default_rng(seed)
    positions, faces = grid(np.linspace(0, 2, columns), np.linspace(0, 1.5, rows))
    positions += rng.uniform(-0.05, 0.05, positions.shape)
    positions[:, 2] = 0.2 * np.sin(3 * positions[:, 0]) * np.cos(2 * positions[:, 1])
    uvs = positions[:, :2] * [0.5, 0.7] + rng.uniform(-0.01, 0.01, (len(positions), 2))
    normals = plus_z(len(positions)) + rng.uniform(-0.3, 0.3, positions.shape)
    normals *= rng.uniform(0.5, 2.0, (len(positions), 1))  # not unit: both must renormalize
    return positions, normals, uvs, faces


def mirrored_sheet() -> Mesh:
    """A 5 x 3 grid over x in [-1, 1] with u = |x|: mirrored at x = 0, the seam column shared."""
    positions, faces = grid(np.linspace(-1, 1, 5), np.linspace(0, 1, 3))
    uvs = np.stack([np.abs(positions[:, 0]), positions[:, 1]], axis=1)
    return positions, plus_z(len(positions)), uvs, faces


def welded_pole_sphere(scale: float = 1.0, segments: int = 16) -> Mesh:
    """uv_sphere(segments, 8) with all north-pole corners welded into vertex 0 at u = 0.5."""
    positions, normals, uvs, faces = arrays_of(uv_sphere(segments, 8))
    faces[faces < segments] = 0
    uvs[0] = (0.5, 0.0)
    return positions * scale, normals, uvs, faces


def analytic_tangents(uvs: F64) -> F64:
    """East, (-sin 2 pi u, cos 2 pi u, 0): dP/du's direction on `torus` and `uv_sphere`."""
    theta = 2 * np.pi * uvs[:, 0]
    return np.stack([-np.sin(theta), np.cos(theta), np.zeros(len(uvs))], axis=1)


def torus_mesh(segments: int) -> Mesh:
    return arrays_of(torus(segments=segments, rings=segments // 2))


def jittered_torus(segments: int, seed: int = 5) -> Mesh:
    """A torus (R = 1, r = 0.35) whose grid lines sit at jittered u and v (by up to 0.3 of a
    step), with exact positions, normals and UVs at those parameters (float32 values): an
    irregular grid, where frames converge at first order."""
    rng = np.random.default_rng(seed)
    rings = segments // 2
    u = (np.arange(segments + 1) + np.r_[0, rng.uniform(-0.3, 0.3, segments - 1), 0]) / segments
    v = (np.arange(rings + 1) + np.r_[0, rng.uniform(-0.3, 0.3, rings - 1), 0]) / rings
    uu, vv = (a.ravel() for a in np.meshgrid(u, v))
    theta = np.where(uu == 1, 0.0, 2 * np.pi * uu)  # the seam copies are bit-identical
    phi = np.where(vv == 1, 0.0, 2 * np.pi * vv)
    ring = 1.0 + 0.35 * np.cos(phi)
    positions = np.stack([ring * np.cos(theta), ring * np.sin(theta), 0.35 * np.sin(phi)], 1)
    normals = np.stack([np.cos(phi) * np.cos(theta), np.cos(phi) * np.sin(theta), np.sin(phi)], 1)
    index = np.arange(len(uu)).reshape(rings + 1, segments + 1)
    a, b = index[:-1, :-1].ravel(), index[:-1, 1:].ravel()
    c, d = index[1:, 1:].ravel(), index[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, c, b], 1), np.stack([a, d, c], 1)])

    def f32(values: F64) -> F64:
        return values.astype(np.float32).astype(np.float64)

    return f32(positions), f32(normals), f32(np.stack([uu, vv], axis=1)), faces


def cone_fan(triangles: int = 8) -> Mesh:
    """A flat fan of `triangles` around the origin (facing +z) whose UVs turn twice as fast as
    the positions (a cone point of the UV map, like z -> z^2): every triangle keeps its
    handedness, and opposite triangles have exactly opposite dP/du, which MikkTSpace's
    sub-groups split."""
    theta = np.arange(triangles) * 2 * np.pi / triangles
    ring = np.stack([np.cos(theta), np.sin(theta), np.zeros(triangles)], axis=1)
    uv_ring = 0.5 + 0.4 * np.stack([np.cos(2 * theta), np.sin(2 * theta)], axis=1)
    faces = np.array([[0, 1 + (j + 1) % triangles, 1 + j] for j in range(triangles)])
    return (
        np.vstack([[0.0, 0.0, 0.0], ring]),
        plus_z(triangles + 1),
        np.vstack([[0.5, 0.5], uv_ring]),
        faces,
    )


def messy_mesh(seed: int) -> Mesh:
    """A small random mesh full of what real files get wrong: vertices on a coarse lattice (so
    positions coincide and triangles degenerate), random unit normals, UVs on a coarse lattice
    plus noise (zero UV areas, mixed handedness), random faces (non-manifold edges, both
    windings), and sometimes exact duplicates of vertices (which MikkTSpace welds)."""
    rng = np.random.default_rng(seed)
    n, m = int(rng.integers(3, 25)), int(rng.integers(1, 40))
    positions = rng.integers(-2, 3, (n, 3)) * rng.choice([1.0, 0.5])
    if rng.random() < 0.5:
        positions = positions + rng.normal(0, 0.01, positions.shape)
    normals = rng.normal(size=(n, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    uvs = rng.integers(0, 3, (n, 2)) / 2
    if rng.random() < 0.5:
        uvs = uvs + rng.normal(0, 0.1, uvs.shape)
    faces = rng.integers(0, n, (m, 3))
    if rng.random() < 0.3:
        copies = rng.integers(0, n, int(rng.integers(1, n)))
        positions = np.vstack([positions, positions[copies]])
        normals = np.vstack([normals, normals[copies]])
        uvs = np.vstack([uvs, uvs[copies]])
        use_copy = rng.random(faces.shape) < 0.3
        faces = np.where(use_copy, n + rng.integers(0, len(copies), faces.shape), faces)
    return positions, normals, uvs, faces
