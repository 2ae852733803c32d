"""Per-vertex surface frames: generated normals and tangent frames (XNA and MikkTSpace modes).

This module owns the geometry of the vertex frame. `generate_normals` is the CalculateNormals
step of the XNA/MonoGame content pipeline and `tangent_frames` is its CalculateTangentFrames step
(the ModelProcessor's "Generate Tangent Frames = True"): Lengyel's per-triangle dP/du and dP/dv,
summed at the triangle's three vertices without weights, Gram-Schmidt against the normal, the
handedness taken from the raw sums, binormal = w * (N x T), one frame per input vertex (nothing is
split or welded). Where the original produces NaN or an arbitrary direction (a zero or parallel
sum, a zero normal, an unreferenced vertex) this module gives a defined fallback frame and says
which vertices got it. `tangent_frames(..., mode="mikktspace")` runs MikkTSpace's algorithm
instead (`mikktspace.py`), which splits vertices, so every `TangentFrames` also says which input
vertex each output vertex came from and gives the faces over the output vertices. The record,
the vector arithmetic and the axis fallback frame both modes share are in `frames.py`.

Conventions (XNA, see also `mesh.py`): triangles are clockwise-front, so a face's outward normal
is (p2 - p0) x (p1 - p0); UVs are D3D UVs with (0, 0) at the top-left of the image, so the tangent
points along +u (right in the image) and the binormal along +v (down the image), which is the
direction DirectX-style (green-down) normal maps store in their green channel.

Everything is vectorized over triangles and vertices (`np.bincount` for the sums) and computed in
float64; results are returned as float32 like the vertex buffers they end up in.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fxcompat.content.frames import (
    F32,
    F64,
    Bool,
    Index,
    TangentFrames,
    columns_of,
    corner_columns,
    cross_rows,
    dot_rows,
    face_blocks,
    fallback_tangents,
    row_lengths,
    scatter_to_vertices,
    unit_rows,
)
from fxcompat.content.mikktspace import mikktspace_frames
from fxcompat.content.tol import tol
from fxcompat.records import record

# The normal given to a vertex that no usable face touches (unreferenced, or only zero-area or
# cancelling faces). MonoGame leaves such normals at zero, which later normalizes to NaN; +Z is
# arbitrary but fixed, so output stays deterministic and finite.
FALLBACK_NORMAL = (0.0, 0.0, 1.0)

# How many offending vertex indices an error message lists before "... and N more".
_MAX_LISTED = 10

# Modes that give exactly one frame per input vertex (what `build_vertex_channels` can use as a
# vertex channel without re-indexing the mesh).
TANGENT_MODES = ("xna",)
# Modes that may split vertices: their `TangentFrames` has more rows than the input and new faces.
SPLITTING_TANGENT_MODES = ("mikktspace",)


@record(frozen=True, slots=True, eq=False)
class _Sums:
    # Per-vertex accumulations over the triangles that touch a vertex (float64 unless noted):
    # tangent/binormal (n, 3) sums of dP/du and dP/dv; magnitude (n,) sum of |dP/du|; mixed (n,)
    # bool, True where contributions of both handednesses meet; skipped, a triangle count.
    tangent: F64
    binormal: F64
    magnitude: F64
    mixed: Bool
    skipped: int  # triangles skipped for a zero UV determinant or non-finite gradients


def generate_normals(positions: ArrayLike, faces: ArrayLike) -> F32:
    """Vertex normals of a clockwise-front triangle mesh, as XNA's CalculateNormals makes them.

    Each face contributes (p2 - p0) x (p1 - p0), whose length is twice the face's area, to its
    three vertices, so the sum is area-weighted (MonoGame averages unit face normals instead;
    area weighting keeps slivers from tipping the result). A vertex with no usable face, or whose
    face normals cancel, gets `FALLBACK_NORMAL` (+Z) instead of MonoGame's zero vector.

    Args:
        positions: (n, 3) float, finite.
        faces: (m, 3) integer vertex indices, clockwise-front.

    Returns:
        (n, 3) float32 unit normals.

    Raises:
        ValueError: on wrong shapes, out-of-range indices or non-finite positions.

    >>> generate_normals([[0, 0, 0], [0, 1, 0], [1, 0, 0]], [[0, 1, 2]])[0].tolist()
    [0.0, 0.0, 1.0]
    """
    pos = _as_points(positions, "positions", 3)
    tri = _as_faces(faces, len(pos))
    _check_finite(pos, "positions")
    normals, _ = _area_weighted_normals(pos, tri)
    return normals.astype(np.float32)


def tangent_frames(
    positions: ArrayLike,
    normals: ArrayLike,
    uvs: ArrayLike,
    faces: ArrayLike,
    mode: str = "xna",
) -> TangentFrames:
    """Tangent frames as XNA's "Generate Tangent Frames" (default) or MikkTSpace computes them.

    **XNA mode** (one frame per input vertex). For each triangle with UV determinant
    det = s1*t2 - s2*t1 != 0 (XNA skips only det exactly 0), dP/du = (t2*Q1 - t1*Q2) / det and
    dP/dv = (s1*Q2 - s2*Q1) / det are added, unnormalized, to all three vertices. Per vertex:
    T = normalize(sum_T - N (N . sum_T)); w = sign((N x sum_T) . sum_B), 0 counting as +1;
    B = w * (N x T). The fallback frame T = normalize(N x X), or N x Y when N is along X, with
    B = N x T and w = +1, replaces the frame where sum_T is empty or cancelled
    (|sum_T| <= tol.tangent_sum_rel * sum |dP/du|, a relative test so that mesh scale does not
    matter) and where sum_T is parallel to N after Gram-Schmidt (where XNA gives NaN).

    **MikkTSpace mode** (`mikktspace.mikktspace_frames`): mmikk/MikkTSpace's algorithm. Corners
    with equal position, normal and UV are welded; each triangle contributes its unit dP/du
    projected onto the vertex's normal plane, weighted by the corner angle, to the group of
    same-handedness triangles connected around the vertex; every corner gets its group's
    frame, and a vertex whose corners fall in different groups (a shared mirror seam, a
    bow-tie) is split: the frames come back per output vertex, with `source` and `faces`
    saying which input vertex and which corners each output vertex stands for. w is the
    triangle's UV handedness (+1 where dP/du x dP/dv points to the front), the same for the
    three corners of a triangle. Where MikkTSpace leaves a zero tangent or its default frame,
    this mode gives a fallback and counts it (see `mikktspace_frames`).

    Input normals are renormalized; a zero or non-finite normal is replaced by the vertex's
    area-weighted face normal (see `generate_normals`).

    `report` counts, in both modes: "normals_replaced" (input vertices with a zero or
    non-finite normal), "unreferenced" (input vertices no face uses), "zero_uv_area_triangles"
    (triangles that contribute nothing because their UV determinant or a gradient is zero),
    "fallback_axis" (output vertices with the N x X or N x Y frame) and "cancelled" (output
    vertices flagged in `cancelled`). MikkTSpace mode adds "degenerate_triangles" (two corners
    at one position), "split_vertices" (k - n), "fallback_unweighted" (all corner angles zero:
    equal weights used) and "fallback_binormal" (dP/du along the normal: T from dP/dv).

    Args:
        positions: (n, 3) float vertex positions, finite.
        normals: (n, 3) float vertex normals (need not be unit).
        uvs: (n, 2) float D3D texture coordinates (TEXCOORD0), finite.
        faces: (m, 3) integer vertex indices, clockwise-front (the result does not depend on the
            order of faces and corners, nor in XNA mode on the winding; in MikkTSpace mode
            reversing the winding negates w, as in MikkTSpace).
        mode: "xna" (MonoGame/XNA CalculateTangentFrames) or "mikktspace".

    Returns:
        The `TangentFrames` of the output vertices (the n input vertices in XNA mode).

    Raises:
        ValueError: for an unknown mode, wrong shapes, out-of-range indices, or NaN/Inf in
            positions or UVs (the message lists the vertex indices).
    """
    modes = TANGENT_MODES + SPLITTING_TANGENT_MODES
    if mode not in modes:
        available = ", ".join(repr(m) for m in modes)
        raise ValueError(f"tangent mode {mode!r} does not exist; available: {available}")
    pos = _as_points(positions, "positions", 3)
    n = len(pos)
    nrm_in = _as_points(normals, "normals", 3, n)
    uv = _as_points(uvs, "uvs", 2, n)
    tri = _as_faces(faces, n)
    _check_finite(pos, "positions")
    _check_finite(uv, "uvs")
    nrm, replaced = _usable_normals(nrm_in, pos, tri)
    del nrm_in  # a copy where the input was float32: not kept while the frames are built
    referenced = np.zeros(n, dtype=np.bool_)
    referenced[tri.ravel()] = True
    report = {
        "normals_replaced": int(replaced.sum()),
        "unreferenced": int(n - np.count_nonzero(referenced)),
    }
    if mode == "mikktspace":
        return mikktspace_frames(pos, nrm, uv, tri, report)
    return _frames_from_sums(nrm, tri, _xna_sums(pos, uv, tri, nrm), report)


# --- input checks -----------------------------------------------------------------------------


def _as_points(values: ArrayLike, name: str, width: int, count: int | None = None) -> F64:
    """`values` as a float64 (k, width) array, checking the shape (and k == count if given)."""
    array = np.asarray(values, dtype=np.float64)
    if array.ndim != 2 or array.shape[1] != width:
        raise ValueError(f"{name} must have shape (n, {width}), got {array.shape}")
    if count is not None and len(array) != count:
        raise ValueError(f"{name} has {len(array)} rows but there are {count} positions")
    return array


def _as_faces(faces: ArrayLike, vertex_count: int) -> Index:
    """`faces` as an int64 (m, 3) array of indices in [0, vertex_count)."""
    array = np.asarray(faces)
    if array.size == 0:
        return np.zeros((0, 3), dtype=np.int64)
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"faces must have shape (m, 3), got {array.shape}")
    if not np.issubdtype(array.dtype, np.integer):
        raise ValueError(f"faces must hold integer indices, got dtype {array.dtype}")
    tri = array.astype(np.int64)
    if tri.min() >= 0 and tri.max() < vertex_count:  # the fast check, then the one that names
        return tri
    bad = np.flatnonzero(((tri < 0) | (tri >= vertex_count)).any(axis=1))
    if bad.size:
        raise ValueError(
            f"faces {format_indices(bad)} index outside the {vertex_count} vertices of the mesh"
        )
    return tri


def _check_finite(values: F64, name: str) -> None:
    """Raise ValueError naming the vertices whose row of `values` holds NaN or Inf."""
    if np.isfinite(values).all():
        return
    bad = np.flatnonzero(~np.isfinite(values).all(axis=1))
    if bad.size:
        raise ValueError(f"{name} contain NaN or Inf at vertices {format_indices(bad)}")


def format_indices(indices: NDArray[np.integer[Any]]) -> str:
    """'3, 7, 9' or '0, 1, ..., 9 and 12 more': offending indices for an error message."""
    shown = ", ".join(str(int(i)) for i in indices[:_MAX_LISTED])
    extra = len(indices) - _MAX_LISTED
    return f"{shown} and {extra} more" if extra > 0 else shown


# --- normals -----------------------------------------------------------------------------------


def _area_weighted_normals(pos: F64, tri: Index) -> tuple[F64, Bool]:
    """(n, 3) unit area-weighted vertex normals and the (n,) mask of vertices that had them."""
    p0, p1, p2 = pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]
    # Clockwise-front: (p2 - p0) x (p1 - p0) points out of the front face (MonoGame's formula).
    face = cross_rows(p2 - p0, p1 - p0)
    _, face_length = unit_rows(face)
    sums = scatter_to_vertices(len(pos), tri, face)
    magnitude = scatter_to_vertices(len(pos), tri, face_length)
    unit, length = unit_rows(sums)
    # Relative: faces whose normals cancel (a sheet and its back) leave only rounding behind.
    usable: Bool = length > tol.normal_sum_rel * magnitude
    normals: F64 = np.where(usable[:, None], unit, np.asarray(FALLBACK_NORMAL))
    return normals, usable


def _usable_normals(normals: F64, pos: F64, tri: Index) -> tuple[F64, Bool]:
    """Unit normals: `normals` renormalized, zero or NaN/Inf rows replaced by face normals;
    and the (n,) mask of the rows that were replaced."""
    if np.isfinite(normals).all():
        finite = np.ones(len(normals), dtype=np.bool_)
        unit, length = unit_rows(normals)
    else:
        finite = np.asarray(np.isfinite(normals).all(axis=1), dtype=np.bool_)
        unit, length = unit_rows(np.where(finite[:, None], normals, 0.0))
    bad: Bool = ~finite | (length < tol.normal_min_length)
    if not bad.any():
        return unit, bad
    # Only computed when some normal is broken: most meshes never pay for it.
    face_normals, _ = _area_weighted_normals(pos, tri)
    replaced: F64 = np.where(bad[:, None], face_normals, unit)
    return replaced, bad


# --- XNA tangent frames ------------------------------------------------------------------------


def _triangle_gradients(pos: list[F64], uv: list[F64], tri: Index) -> tuple[F64, F64, Bool, F64]:
    """Per-triangle dP/du, dP/dv (m, 3) float64, the (m,) mask of triangles that count, and
    (m, 3) vectors along dP/du x dP/dv, for the faces `tri` of the vertices whose position and
    UV columns are `pos` and `uv` (see `frames.columns_of`).

    A triangle counts when its UV determinant is not exactly zero (XNA's test against
    float.Epsilon = 1.4e-45 skips only exact zeros; float64 differences of float32 inputs are
    exact, so `det != 0` is the same test) and its gradients are finite (a determinant so small
    that 1/det overflows would otherwise spread Inf to the whole vertex). dP/du x dP/dv equals
    (Q1 x Q2) / det, so sign(det) * (Q1 x Q2) gives its direction without dividing.
    """
    p = corner_columns(pos, tri)
    u, v = corner_columns(uv, tri)
    q1 = np.stack([c[:, 1] - c[:, 0] for c in p], axis=1)
    q2 = np.stack([c[:, 2] - c[:, 0] for c in p], axis=1)
    s1, s2 = (u[:, 1] - u[:, 0])[:, None], (u[:, 2] - u[:, 0])[:, None]
    t1, t2 = (v[:, 1] - v[:, 0])[:, None], (v[:, 2] - v[:, 0])[:, None]
    det = s1 * t2 - s2 * t1
    with np.errstate(over="ignore", invalid="ignore"):
        inverse = np.divide(1.0, det, out=np.zeros_like(det), where=det != 0)
        du = (t2 * q1 - t1 * q2) * inverse
        dv = (s1 * q2 - s2 * q1) * inverse
    used = det[:, 0] != 0
    if not (np.isfinite(du).all() and np.isfinite(dv).all()):
        used &= np.isfinite(du).all(axis=1) & np.isfinite(dv).all(axis=1)
    if not used.all():
        du = np.where(used[:, None], du, 0.0)
        dv = np.where(used[:, None], dv, 0.0)
    orientation = cross_rows(q1, q2) * (np.sign(det) * used[:, None])
    return du, dv, used, orientation


def _corner_sides(nrm: list[F64], tri: Index, orientation: F64) -> F64:
    """(m, 3) N . (dP/du x dP/dv) at each corner of the faces `tri`, with the corner vertex's
    normal (`nrm` its columns): the sign is the corner's UV handedness, which does not depend
    on the triangle's winding (reversing it negates det and both numerators). `orientation`
    (m, 3) is along dP/du x dP/dv, zero for triangles that do not count."""
    n = corner_columns(nrm, tri)
    side: F64 = n[0] * orientation[:, 0:1] + n[1] * orientation[:, 1:2]
    side += n[2] * orientation[:, 2:3]
    return side


def _xna_sums(pos: F64, uv: F64, tri: Index, nrm: F64) -> _Sums:
    """Lengyel's unweighted per-vertex sums of dP/du and dP/dv, as XNA accumulates them.

    The per-triangle work goes block by block of faces (`frames.face_blocks`), so that only
    its results are full-size arrays; `mixed` marks the vertices where corners of both UV
    handednesses meet (positive and negative `_corner_sides`).
    """
    m, n = len(tri), len(pos)
    du, dv, used = np.zeros((m, 3)), np.zeros((m, 3)), np.zeros(m, dtype=np.bool_)
    positive, negative = np.zeros((m, 3), dtype=np.bool_), np.zeros((m, 3), dtype=np.bool_)
    columns = (columns_of(pos), columns_of(uv), columns_of(nrm))
    for faces in face_blocks(m):
        block = tri[faces]
        du[faces], dv[faces], used[faces], orientation = _triangle_gradients(
            columns[0], columns[1], block
        )
        side = _corner_sides(columns[2], block, orientation)
        positive[faces], negative[faces] = side > 0, side < 0
    vertex = tri.ravel()
    both = np.bincount(vertex[positive.ravel()], minlength=n) > 0
    both &= np.bincount(vertex[negative.ravel()], minlength=n) > 0
    return _Sums(
        tangent=scatter_to_vertices(n, tri, du),
        binormal=scatter_to_vertices(n, tri, dv),
        magnitude=scatter_to_vertices(n, tri, row_lengths(du)),
        mixed=both,
        skipped=int(m - np.count_nonzero(used)),
    )


def _frames_from_sums(nrm: F64, tri: Index, sums: _Sums, report: dict[str, int]) -> TangentFrames:
    """Gram-Schmidt, handedness and fallback for every vertex, from the per-vertex sums."""
    sum_t, length_t = unit_rows(sums.tangent)
    sum_b, _ = unit_rows(sums.binormal)
    # `not >` rather than `<=`, so a NaN length (an overflowed sum) also counts as degenerate.
    degenerate = ~(length_t > tol.tangent_sum_rel * sums.magnitude)
    projected, length_p = unit_rows(sum_t - nrm * dot_rows(nrm, sum_t)[:, None])
    # sum_t is unit here, so length_p is the sine of the angle between the sum and N.
    fallback = degenerate | ~(length_p > tol.tangent_parallel_rel)
    tangents = projected
    tangents[fallback] = fallback_tangents(nrm[fallback])
    # The handedness uses the raw sums, as XNA does (scaling them to unit keeps the sign).
    side = dot_rows(cross_rows(nrm, sum_t), sum_b)
    handedness = np.where(fallback | (side >= 0), 1.0, -1.0)
    binormals = handedness[:, None] * cross_rows(nrm, tangents)
    cancelled = sums.mixed | (degenerate & (sums.magnitude > 0))
    report = {
        **report,
        "zero_uv_area_triangles": sums.skipped,
        "fallback_axis": int(fallback.sum()),
        "cancelled": int(cancelled.sum()),
    }
    return TangentFrames(
        tangents=tangents.astype(np.float32),
        binormals=binormals.astype(np.float32),
        handedness=handedness.astype(np.float32),
        normals=nrm.astype(np.float32),
        fallback=fallback,
        cancelled=cancelled,
        source=np.arange(len(nrm), dtype=np.int64),
        faces=tri,
        report=report,
    )


__all__ = [
    "FALLBACK_NORMAL",
    "SPLITTING_TANGENT_MODES",
    "TANGENT_MODES",
    "TangentFrames",
    "format_indices",
    "generate_normals",
    "tangent_frames",
]
