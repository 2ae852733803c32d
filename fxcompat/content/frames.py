"""What both tangent-frame modes share: `TangentFrames`, vector arithmetic, the axis frame.

`tangents.py` (XNA mode and the entry point `tangent_frames`) and `mikktspace.py` (MikkTSpace
mode) build on this module, so neither needs the other's internals: the record both return,
row-wise arithmetic on (k, 3) float64 arrays (unit vectors and lengths without underflow or
overflow, cross and dot products, per-vertex sums by `np.bincount`), XNA's fallback tangent
N x X (or N x Y), which both modes give where no regular frame exists, and the blocks of faces
both modes do their per-triangle work in.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fxcompat.content.tol import tol
from fxcompat.records import record

F64 = NDArray[np.float64]
F32 = NDArray[np.float32]
Bool = NDArray[np.bool_]
Index = NDArray[np.int64]

# Faces per block of per-triangle work: a block's temporaries, arrays of a few hundred kB, stay
# in the CPU's caches and are reused by the allocator, so only the results are full-size arrays
# (2**13 to 2**15 measure alike; the Python overhead per block stays small).
FACE_BLOCK = 1 << 14


@record(frozen=True, slots=True, eq=False)
class TangentFrames:
    # One frame per output vertex (k of them; k = n, the input vertex count, in XNA mode, and
    # k >= n in MikkTSpace mode, where split vertices are appended after the n input ones),
    # float32 except the masks and indices:
    # tangents (k, 3) unit, along +u; binormals (k, 3) unit, = handedness * (normals x tangents);
    # handedness (k,) in {-1, +1}; normals (k, 3) the unit normals the frames were built against
    # (the input normals, renormalized, with zero or non-finite ones replaced by face normals);
    # fallback (k,) bool, True where the frame is not the mode's regular one: in XNA mode the
    # fallback N x X (or N x Y) with w = +1 because the tangent sum was empty, cancelled or
    # parallel to the normal; in MikkTSpace mode any of the fallbacks `report` counts;
    # cancelled (k,) bool, True where non-zero contributions summed to nothing, or (XNA mode)
    # where contributions of opposite UV handedness meet at one vertex (a mirror seam shared by
    # both halves): XNA keeps such vertices, and the caller should split them;
    # source (k,) int64, the input vertex each output vertex copies (its position, UV, colour):
    # arange(n) in XNA mode; in MikkTSpace mode source[:n] == arange(n) and source[n:] are the
    # vertices that were split; faces (m, 3) int64, the input faces re-indexed to the output
    # vertices (corner j of face f became output vertex faces[f, j]; the input faces in XNA
    # mode); report: count per fallback or input problem, keys listed in `tangent_frames`.
    tangents: F32
    binormals: F32
    handedness: F32
    normals: F32
    fallback: Bool
    cancelled: Bool
    source: Index
    faces: Index
    report: dict[str, int]


# --- vector arithmetic -------------------------------------------------------------------------


def unit_rows(vectors: F64) -> tuple[F64, F64]:
    """Row-wise unit vectors and lengths of finite (k, 3) float64 `vectors`.

    Lengths from 1e-300 to 1e300 neither underflow nor overflow: rows whose squared length is
    outside [1e-280, 1e280] are divided by their largest absolute component before squaring.
    Zero rows give a zero vector and length 0.
    """
    # Column arithmetic: reductions along a length-3 axis are several times slower in numpy.
    x, y, z = vectors[:, 0], vectors[:, 1], vectors[:, 2]
    length = row_lengths(vectors)
    inverse = np.divide(1.0, length, out=np.zeros_like(length), where=length > 0)
    unit = np.stack([x * inverse, y * inverse, z * inverse], axis=1)
    return unit, length


def row_lengths(vectors: F64) -> F64:
    """Row lengths of finite (k, 3) float64 `vectors`, without underflow or overflow: rows whose
    squared length is outside [1e-280, 1e280] are scaled by their largest component first."""
    x, y, z = vectors[:, 0], vectors[:, 1], vectors[:, 2]
    square = x * x + y * y + z * z
    safe = (square > SQUARE_MIN) & (square < SQUARE_MAX)
    length: F64 = np.sqrt(square)
    if not safe.all():
        length[~safe] = scaled_length(x[~safe], y[~safe], z[~safe])
    return length


# Squared lengths in this range were computed without underflow or overflow of their terms.
SQUARE_MIN, SQUARE_MAX = 1e-280, 1e280


def scaled_length(x: F64, y: F64, z: F64) -> F64:
    """Lengths of the vectors (x, y, z), each scaled by its largest component before squaring."""
    scale = np.maximum(np.maximum(np.abs(x), np.abs(y)), np.abs(z))
    safe_scale = np.where(scale > 0, scale, 1.0)
    x, y, z = x / safe_scale, y / safe_scale, z / safe_scale
    length: F64 = np.sqrt(x * x + y * y + z * z) * scale
    return length


def cross_rows(a: F64, b: F64) -> F64:
    """Row-wise cross product of two (k, 3) float64 arrays (written out: faster than np.cross)."""
    ax, ay, az = a[:, 0], a[:, 1], a[:, 2]
    bx, by, bz = b[:, 0], b[:, 1], b[:, 2]
    return np.stack([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx], axis=1)


def dot_rows(a: F64, b: F64) -> F64:
    """Row-wise dot product of two (k, 3) float64 arrays, shape (k,)."""
    result: F64 = np.einsum("ij,ij->i", a, b)
    return result


def scatter_to_vertices(count: int, tri: Index, per_face: F64) -> F64:
    """Sum per-face values, (m,) or (m, k) float64, into each face's three vertices: (count, ...).

    np.bincount adds every repeated index (a vertex appears in many faces), unlike fancy-index
    `+=`, and is several times faster than np.add.at; its summation order is fixed, so results
    are deterministic. One bincount per corner column needs no repeated copy of the values.
    """
    corners = [np.ascontiguousarray(tri[:, k]) for k in range(3)]

    def summed(values: F64) -> F64:
        total: F64 = sum((per_vertex_sums(c, values, count) for c in corners), np.zeros(count))
        return total

    if per_face.ndim == 1:
        return summed(per_face)
    return np.stack([summed(np.ascontiguousarray(column)) for column in per_face.T], axis=1)


def face_blocks(count: int) -> Iterator[slice]:
    """Slices of `FACE_BLOCK` faces covering `count` faces."""
    for start in range(0, count, FACE_BLOCK):
        yield slice(start, start + FACE_BLOCK)


def columns_of(values: NDArray[Any], dtype: type = np.float64) -> list[NDArray[Any]]:
    """Contiguous copies of the columns of `values` (for `corner_columns`)."""
    return [np.ascontiguousarray(values[:, k], dtype=dtype) for k in range(values.shape[1])]


def corner_columns(columns: list[F64], tri: Index) -> list[F64]:
    """column[tri] for each of the contiguous `columns` (see `columns_of`), shaped like `tri`:
    np.take of a contiguous column gathers several times faster than indexing rows."""
    return [np.take(column, tri) for column in columns]


def per_vertex_sums(corners: Index, weights: NDArray[Any], count: int) -> F64:
    """(count,) float64 sums of `weights` (one per corner) by the corner's vertex index."""
    return np.asarray(np.bincount(corners, weights=weights, minlength=count), dtype=np.float64)


def fallback_tangents(nrm: F64) -> F64:
    """XNA's fallback tangent: normalize(N x X), or normalize(N x Y) where N is along X."""
    zeros = np.zeros(len(nrm))
    along_x, length_x = unit_rows(np.stack([zeros, nrm[:, 2], -nrm[:, 1]], axis=1))  # N x (1,0,0)
    along_y, _ = unit_rows(np.stack([-nrm[:, 2], zeros, nrm[:, 0]], axis=1))  # N x (0,1,0)
    chosen: F64 = np.where((length_x > tol.fallback_axis_min)[:, None], along_x, along_y)
    return chosen


__all__ = [
    "F32",
    "F64",
    "FACE_BLOCK",
    "SQUARE_MAX",
    "SQUARE_MIN",
    "Bool",
    "Index",
    "TangentFrames",
    "columns_of",
    "corner_columns",
    "cross_rows",
    "dot_rows",
    "face_blocks",
    "fallback_tangents",
    "per_vertex_sums",
    "row_lengths",
    "scaled_length",
    "scatter_to_vertices",
    "unit_rows",
]
