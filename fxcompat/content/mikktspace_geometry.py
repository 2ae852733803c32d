"""The per-corner geometry of MikkTSpace mode: edges, directions, corner angles and weights.

`mikktspace.mikktspace_frames` starts here (steps 2, 3 and the weights of step 6 in its
docstring): which triangles are degenerate, each triangle's unit dP/du and dP/dv and UV
handedness, and each corner's angle in its normal's plane and weight. Shapes follow
`mikktspace`: per corner (3, m), per face (m,). The work is done in blocks of faces, so that
only the results are full-size arrays and a block's temporaries stay in the CPU's caches; every
value is the one a whole-mesh computation gives. Only `mikktspace` uses it.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fxcompat.content.frames import (
    F64,
    SQUARE_MAX,
    SQUARE_MIN,
    Bool,
    Index,
    columns_of,
    face_blocks,
    scaled_length,
)
from fxcompat.content.mikktspace_spaces import F32, Signs, Vec, each
from fxcompat.content.tol import tol
from fxcompat.records import record

NEXT, PREV = [1, 2, 0], [2, 0, 1]  # rows of corner i + 1 and i - 1


@record(frozen=True, slots=True)
class Geometry:
    # Per face (m,): du, dv the unit dP/du and dP/dv directions (float64; zero where the
    # triangle contributes nothing); orient its handedness (int8: +1, -1, or 0 where it
    # contributes nothing or is degenerate, see `_triangle_directions`); degenerate True for
    # two corners at one position; zero_uv True where a non-degenerate triangle contributes
    # nothing. Per corner (3, m) float32: angle the corner angle in the normal plane, weight
    # angle / |du projected| (0 where the triangle does not count), see `_corner_weights`.
    du: Vec
    dv: Vec
    orient: Signs
    degenerate: Bool
    zero_uv: Bool
    angle: F32
    weight: F32


def blocks(tri: Index) -> Iterator[tuple[slice, Index]]:
    """The faces block by block (`frames.face_blocks`): the slice and its (3, b) corners."""
    for faces in face_blocks(len(tri)):
        yield faces, np.ascontiguousarray(tri[faces].T)


def geometry(pos: F64, nrm: F64, uv: F64, tri: Index) -> Geometry:
    """Per-face directions and per-corner weights of the mesh, block by block of faces.

    Every value is the one a whole-mesh computation gives: blocks only bound the size of the
    temporaries. Two passes, because the corner angles scale the edges by the largest edge of
    the whole mesh (`_scale_edges`): the first finds the edges (kept as float32 for the angles),
    the degenerate triangles and the directions, the second the angles and weights.
    """
    positions = columns_of(pos)
    du, dv, orient, degenerate, edges, largest = _directions(positions, columns_of(uv), tri)
    zero_uv = (orient == 0) & ~degenerate
    orient[degenerate] = 0
    _scale_edges(edges, largest, positions, tri)
    angle, weight = _weights(edges, columns_of(nrm, np.float32), du, orient != 0, tri)
    return Geometry(du, dv, orient, degenerate, zero_uv, angle, weight)


def _directions(
    positions: list[F64], texcoords: list[F64], tri: Index
) -> tuple[Vec, Vec, Signs, Bool, Vec, float]:
    """The first pass: per face unit dP/du, dP/dv, handedness and degeneracy; per corner the
    float32 edges; and the largest edge component (all from position and UV columns)."""
    m = len(tri)
    du, dv = _zero_vec(m), _zero_vec(m)
    orient = np.zeros(m, dtype=np.int8)
    degenerate = np.zeros(m, dtype=np.bool_)
    edges = (np.zeros((3, m), np.float32), np.zeros((3, m), np.float32),
             np.zeros((3, m), np.float32))  # fmt: skip
    largest = 0.0
    for faces, corner in blocks(tri):
        edge = each(_gathered(positions, corner), _edges)
        largest = max(largest, *(max(float(e.max()), -float(e.min())) for e in edge))
        for whole, part in zip(edges, edge, strict=True):
            whole[:, faces] = part
        degenerate[faces] = _coincident_corners(edge)
        u, v = (np.take(c, corner) for c in texcoords)
        block_du, block_dv, orient[faces] = _triangle_directions(edge, u, v)
        for whole, part in zip((*du, *dv), (*block_du, *block_dv), strict=True):
            whole[faces] = part
    return du, dv, orient, degenerate, edges, largest


def _weights(edges: Vec, normals: list[F32], du: Vec, good: Bool, tri: Index) -> tuple[F32, F32]:
    """The second pass: (3, m) corner angles and weights (see `_corner_weights`) from the
    scaled float32 edges, the float32 normal columns and the unit dP/du."""
    m = len(tri)
    angle, weight = np.zeros((3, m), np.float32), np.zeros((3, m), np.float32)
    for faces, corner in blocks(tri):
        n = _gathered(normals, corner)
        edge = (edges[0][:, faces], edges[1][:, faces], edges[2][:, faces])
        direction = (du[0][faces].astype(np.float32), du[1][faces].astype(np.float32),
                     du[2][faces].astype(np.float32))  # fmt: skip
        angle[:, faces], weight[:, faces] = _corner_weights(edge, n, direction, good[faces])
    return angle, weight


def _gathered(columns: list[NDArray[Any]], corner: Index) -> Vec:
    """The three `columns` (of positions or normals) at each corner of a block."""
    return (np.take(columns[0], corner), np.take(columns[1], corner), np.take(columns[2], corner))


def _zero_vec(count: int) -> Vec:
    return (np.zeros(count), np.zeros(count), np.zeros(count))


def _edges(corner: F64) -> F64:
    """(3, m) differences corner i + 1 - corner i of a (3, m) per-corner array."""
    edge = corner[NEXT]
    edge -= corner
    return edge


def _scale_edges(edges: Vec, largest: float, positions: list[F64], tri: Index) -> None:
    """Scale the float32 `edges` in place by the power of two that brings the largest to about 1.

    Angles do not depend on scale; scaled, products of float32 edges neither overflow nor
    underflow for meshes from 1e-300 to 1e300 across. Where float32 holds the edges, scaling
    the float32 values is exact; otherwise the float64 edges are computed again and scaled
    before the cast.
    """
    exponent = int(np.frexp(largest)[1]) if largest > 0 else 0
    if abs(exponent) < 60:
        for e in edges:
            e *= np.float32(2.0**-exponent)
        return
    for faces, corner in blocks(tri):
        for whole, column in zip(edges, positions, strict=True):
            whole[:, faces] = _edges(np.take(column, corner)) * 2.0**-exponent


def _coincident_corners(edge: Vec) -> Bool:
    """(m,) True for triangles with two corners at exactly the same position (a zero edge:
    x - y == 0 exactly when x == y, for finite floats)."""
    zero = (edge[0] == 0) & (edge[1] == 0) & (edge[2] == 0)
    degenerate: Bool = zero[0] | zero[1] | zero[2]
    return degenerate


def _triangle_directions(edge: Vec, u: F64, v: F64) -> tuple[Vec, Vec, Signs]:
    """Per triangle: unit dP/du and dP/dv directions ((m,) arrays) and the handedness (m,),
    from the (3, m) edges and corner UVs.

    Handedness +1 where the UV determinant in the clockwise (XNA) corner order is negative,
    i.e. where the reference, run on the counter-clockwise mesh, calls the triangle
    "orientation preserving"; 0 where the determinant or a gradient is zero or not finite (the
    triangle contributes nothing). The directions are Lengyel's numerators times sign(det),
    normalized, which never divides by a tiny determinant.
    """
    q1 = each(edge, lambda e: e[0])  # p1 - p0
    q2 = each(edge, lambda e: -e[2])  # p2 - p0
    s1, s2 = u[1] - u[0], u[2] - u[0]
    t1, t2 = v[1] - v[0], v[2] - v[0]
    det = s1 * t2 - s2 * t1
    sign = np.sign(det)
    with np.errstate(over="ignore", invalid="ignore"):
        du, inverse_u = _normalized(_combine(t2, q1, -t1, q2), sign)
        dv, inverse_v = _normalized(_combine(s1, q2, -s2, q1), sign)
    usable = (det != 0) & (inverse_u != 0) & (inverse_v != 0)
    orient = (-sign * usable).astype(np.int8)
    if not usable.all():
        du, dv = each(du, lambda d: d * usable), each(dv, lambda d: d * usable)
    return du, dv, orient


def _combine(a: F64, x: Vec, b: F64, y: Vec) -> Vec:
    """a x + b y, component by component."""
    return (a * x[0] + b * y[0], a * x[1] + b * y[1], a * x[2] + b * y[2])


def _normalized(vector: Vec, sign: F64) -> tuple[Vec, F64]:
    """`vector` times `sign` divided by its length, and sign / length (0 for a zero or
    non-finite vector)."""
    x, y, z = vector
    square = x * x + y * y + z * z
    safe = (square > SQUARE_MIN) & (square < SQUARE_MAX)  # no square under- or overflowed
    length = np.sqrt(square)
    if safe.all():  # the usual case: every length is finite and positive
        inverse = sign / length
        return each(vector, lambda c: c * inverse), inverse
    with np.errstate(invalid="ignore"):
        length[~safe] = scaled_length(x[~safe], y[~safe], z[~safe])
    finite = np.isfinite(length) & (length > 0)
    inverse = np.divide(sign, length, out=np.zeros_like(length), where=finite)
    if finite.all() or all(np.isfinite(c).all() for c in vector):  # then c * 0 = 0 where unused
        return each(vector, lambda c: c * inverse), inverse
    return each(vector, lambda c: np.where(finite, c * inverse, 0.0)), inverse


def _dot(a: Vec, b: Vec) -> NDArray[Any]:
    result: NDArray[Any] = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    return result


def _cross3(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _corner_weights(edge: Vec, n: Vec, du: Vec, good: Bool) -> tuple[F32, F32]:
    """(3, m) corner angles and weights angle / |du projected| (0 where `good` is False or du
    is along the normal), from float32 scaled edges, vertex normals and unit dP/du.

    The weights are computed in float32 (relative error about 1e-7, far below what a weight
    needs; the reference computes them in float32 too), which halves the memory traffic of the
    largest arrays; directions and sums stay float64.
    """
    angle = _corner_angles(edge, n)
    # |du projected| = sqrt(1 - (n.du)^2) for unit du and n; factored for accuracy near 1.
    along = _dot(n, du)
    projected = np.sqrt(np.maximum((1.0 - along) * (1.0 + along), 0.0, dtype=np.float32))
    usable = (projected > tol.tangent_parallel_rel) & good
    weight: F32 = np.divide(angle, projected, out=np.zeros_like(angle), where=usable)
    return angle, weight


def _corner_angles(edge: Vec, n: Vec) -> F32:
    """(3, m) angle at each corner between its two edges projected onto the normal's plane.

    With a = previous - this and b = next - this, projecting leaves n.(a x b) unchanged and
    turns a.b into a.b - (n.a)(n.b); a x b is the same at the three corners of a triangle.
    atan2 keeps sharp and flat corners accurate where acos(dot) loses half the digits. An
    edge along the normal projects to zero; the reference then takes the cosine as 0 (it does
    not normalize a zero vector), so such a corner weighs pi/2, here too.
    """
    before = each(edge, lambda e: e[PREV])  # edge i - 1: corner i - 1 -> i
    face = _cross3(each(before, lambda e: -e[0]), each(edge, lambda e: e[0]))
    across = np.abs(_dot(n, face))
    along = _dot(n, before) * _dot(n, edge) - _dot(before, edge)
    angle: F32 = np.arctan2(across, along)
    flat = np.flatnonzero(across.ravel() == 0)  # candidates: both vanish for a zero edge
    np.put(angle, flat[along.ravel()[flat] == 0], np.float32(np.pi / 2))
    return angle
