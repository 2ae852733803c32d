"""MikkTSpace tangent frames: the algorithm of mmikk/MikkTSpace v1.0, vectorized in numpy.

This module owns `tangent_frames(..., mode="mikktspace")`. It follows the reference's steps
(research-notes/tangents.md §1b), written from their description:

1. **Weld** corners whose position, normal and UV are all equal (`==`, as the reference
   compares floats), so the result depends neither on the index buffer nor on face order.
2. **Degenerate triangles** (two corners at exactly one position) are set aside; afterwards each
   of their corners copies the frame of the first other corner at the same welded vertex.
3. **Per triangle**: the unit directions of dP/du and dP/dv, and the UV handedness. A triangle
   whose UV determinant or either gradient is zero contributes nothing ("group with any"): it
   joins the handedness of its neighbours.
4. **Groups**: at each welded vertex, the triangles connected through shared edges and of the
   same handedness form one group, so a vertex is split where handedness changes (mirror
   seams) or where the fans around it are not connected (bow-ties). An edge pairs with an
   edge of opposite direction between the same two vertices, the k-th of one direction with
   the k-th of the other in face order, as the reference's sorted pairing does where more
   than two triangles share an edge.
5. **Sub-groups**: a corner leaves out the group's triangles whose projected tangent or
   bitangent is exactly opposite to its own (the reference's 180° angular threshold, whose
   `cos > -1` test only splits exact opposites; "exact" as far as float32 can tell).
6. **Frame**: the sum over the corner's (sub-)group of each triangle's dP/du direction,
   projected onto the vertex normal's plane and normalized, weighted by the triangle's corner
   angle between its two edges projected onto that plane; normalized. w is the group's
   handedness and the binormal is w * (N x T).

The reference writes one frame per face corner; here the corners of one input vertex that have
the same tangent space share an output vertex, input vertices keep their indices, and the extra
copies a split makes are appended (`TangentFrames.source`, `.faces`). The sums, sub-groups and
fallbacks of the spaces are in `mikktspace_spaces.py`.

Where the reference's result is not a usable frame, this mode differs on purpose, and counts
each case in `TangentFrames.report` and marks it in `.fallback`:

- a zero tangent sum because every corner angle is zero (a sliver's sharp corners): the
  unweighted sum of the projected directions ("fallback_unweighted");
- dP/du along the normal, so the projected tangents vanish: T = w * normalize(B x N) from the
  binormal sum ("fallback_binormal");
- a weighted sum that cancels (a welded pole with an odd number of segments, where the
  reference's direction is rounding noise): the next fallback that is usable, marked in
  `.cancelled`;
- nothing usable (zero UV area all around the vertex, a degenerate triangle with no other
  corner to copy, an unreferenced vertex): XNA's axis frame N x X, or N x Y
  ("fallback_axis"), where the reference keeps (1, 0, 0) with w = -1 or a zero vector; the
  corners of a vertex that get it share one output vertex;
- the handedness a "group with any" triangle joins is decided by a majority of its edge
  neighbours (ties: +1), not by the group that reaches it first, so that the result does not
  depend on face order (the reference's one order dependency).

Normals are the ones `tangent_frames` made usable (renormalized, zero ones replaced), and the
weld compares those. Conventions are XNA's (clockwise-front faces, D3D UVs): the algorithm runs
as the reference would on the counter-clockwise mesh, so w = +1 where dP/du x dP/dv points out
of the front face, as in XNA mode, and the three corners of a triangle share one w.

Layout: a per-corner quantity is a (3, m) array whose row i holds corner i of every face, so
per-face (m,) values broadcast along contiguous rows (numpy is several times slower broadcasting
(m, 1) against (m, 3)); the flat corner index is c = i m + f, and vectors are triples of such
arrays. Where the reference's face order matters (edge pairing on non-manifold edges, which
corner a degenerate triangle copies, the numbering of split vertices) the face-order rank of a
corner, 3f + i, is used instead.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from fxcompat.content.frames import (
    F64,
    SQUARE_MAX,
    SQUARE_MIN,
    Bool,
    Index,
    TangentFrames,
    cross_rows,
    fallback_tangents,
    scaled_length,
)
from fxcompat.content.mikktspace_spaces import (
    AXIS,
    BINORMAL,
    F32,
    REGULAR,
    U64,
    UNWEIGHTED,
    Corners,
    Hashes,
    Signs,
    Spaces,
    Vec,
    append_space,
    each,
    mix64,
    rank,
    tangent_spaces,
)
from fxcompat.content.tol import tol
from fxcompat.records import record

_NEXT, _PREV = [1, 2, 0], [2, 0, 1]  # rows of corner i + 1 and i - 1
_KIND_NAMES = {UNWEIGHTED: "fallback_unweighted", BINORMAL: "fallback_binormal"}


def mikktspace_frames(
    pos: F64, nrm: F64, uv: F64, tri: Index, report: dict[str, int]
) -> TangentFrames:
    """MikkTSpace frames of a validated mesh (see the module docstring).

    Args:
        pos: (n, 3) float64 finite positions.
        nrm: (n, 3) float64 unit normals (as `tangents.tangent_frames` makes them usable).
        uv: (n, 2) float64 finite D3D UVs.
        tri: (m, 3) int64 clockwise-front faces, indices in range.
        report: counts so far (normals replaced, unreferenced vertices); extended and returned.

    Returns:
        `TangentFrames` of k >= n output vertices; `faces` holds the re-indexed triangles.
    """
    mesh = _Mesh.gather(pos, nrm, uv, tri)
    degenerate = _coincident_corners(mesh.edge)
    du, dv, orient = _triangle_directions(mesh)
    zero_uv = (orient == 0) & ~degenerate
    orient[degenerate] = 0
    good = orient != 0  # the triangles that contribute
    pairs = _pair_edges(mesh, degenerate, len(pos))
    if zero_uv.any():
        orient = _resolve_orientation(orient, zero_uv, pairs)
    links = _corner_links(pairs, orient)
    group, first = _fan_groups(*links, mesh, len(pos))
    corners = _corners(mesh, du, dv, np.tile(orient, 3), good, group, first, nrm)
    spaces = tangent_spaces(corners)
    space = _copy_for_degenerate(spaces, mesh, np.tile(degenerate, 3))
    space = _share_axis_frames(spaces, space, len(tri))
    out = _output_vertices(mesh, tri, space, spaces.first, len(pos))
    report = {
        **report,
        "zero_uv_area_triangles": int(zero_uv.sum()),
        "degenerate_triangles": int(degenerate.sum()),
        "split_vertices": len(out.source) - len(pos),
    }
    return _result(out, spaces, nrm, report)


# --- input arrays and welding ------------------------------------------------------------------


@record(frozen=True, slots=True)
class _Mesh:
    # The mesh per corner, each array (3, m): edge the edge from corner i to i + 1 (float64);
    # n the vertex normal (float32, for the corner angles); u, v the UV; welded the weld label
    # of the corner's vertex; vertex the input vertex. (A corner's face-order rank is `rank`.)
    edge: Vec
    n: Vec
    u: F64
    v: F64
    welded: Index
    vertex: Index

    @staticmethod
    def gather(pos: F64, nrm: F64, uv: F64, tri: Index) -> _Mesh:
        """Per-corner arrays (np.take of contiguous columns, the fastest gather numpy has)."""
        vertex = np.ascontiguousarray(tri.T)

        def column(values: F64, k: int, dtype: type = np.float64) -> NDArray[Any]:
            return np.take(np.ascontiguousarray(values[:, k], dtype=dtype), vertex)

        edge = each((column(pos, 0), column(pos, 1), column(pos, 2)), _edges)
        n = (column(nrm, 0, np.float32), column(nrm, 1, np.float32), column(nrm, 2, np.float32))
        welded = np.take(_weld(pos, nrm, uv), vertex)
        return _Mesh(edge, n, column(uv, 0), column(uv, 1), welded, vertex)


def _edges(corner: F64) -> F64:
    """(3, m) differences corner i + 1 - corner i of a (3, m) per-corner array."""
    edge = corner[_NEXT]
    edge -= corner
    return edge


def _from_order(order: Index, faces: int) -> Index:
    """Flat corner index i m + f of the corners with face-order rank 3f + i."""
    flat: Index = (order % 3) * faces + order // 3
    return flat


def _stable_order(keys: Index, bound: int) -> Index:
    """np.argsort(keys, kind="stable") for int64 keys in [0, bound)."""
    return _sorted(keys, bound)[0]


def _sorted(keys: Index, bound: int) -> tuple[Index, Index]:
    """The stable sorting order of int64 `keys` in [0, bound), and the sorted keys.

    Packing each position into the key's low bits and sorting values is several times faster
    than numpy's stable argsort; where the packed value would overflow, argsort is used.
    """
    bits = max(len(keys) - 1, 1).bit_length()
    if bound < 2 ** (63 - bits):
        packed = np.sort((keys << bits) | np.arange(len(keys)))
        return packed & ((1 << bits) - 1), packed >> bits
    order = np.argsort(keys, kind="stable").astype(np.int64)
    return order, keys[order]


def _weld(pos: F64, nrm: F64, uv: F64) -> Index:
    """(n,) weld label of each vertex: the smallest index of a vertex with equal position,
    normal and UV (compared with ==, so -0.0 equals 0.0: adding 0.0 makes their bits equal).

    Only vertices whose position hashes like another's can weld; their whole rows are hashed
    and sorted by hash, and the rows of one hash run compared exactly. Runs that mix different
    rows (hash collisions) are resolved by np.unique.
    """
    labels = np.arange(len(pos), dtype=np.int64)
    candidates = _colliding(pos + 0.0)
    if candidates.size:
        rows = np.concatenate([pos[candidates], nrm[candidates], uv[candidates]], axis=1) + 0.0
        labels[candidates] = candidates[_weld_rows(rows)]
    return labels


def _colliding(rows: F64) -> Index:
    """Indices of the rows whose hash equals another row's (every equal row among them)."""
    if len(rows) < 2:
        return np.zeros(0, dtype=np.int64)
    digest = _digest(np.ascontiguousarray(rows).view(U64))
    order = np.argsort(digest)
    sorted_digest = digest[order]
    same = sorted_digest[1:] == sorted_digest[:-1]
    repeated = np.r_[same, False] | np.r_[False, same]
    return np.sort(order[repeated])


def _digest(bits: Hashes) -> Hashes:
    """A 64-bit hash of each row of `bits`. Mixed after every column: a linear combination
    (xor, multiply) would hash (x, y) and (-x, -y) alike, the sign bits cancelling."""
    digest = np.zeros(len(bits), dtype=U64)
    for k in range(bits.shape[1]):
        digest = mix64(digest ^ bits[:, k])
    return digest


def _weld_rows(rows: F64) -> Index:
    """`_weld` of the rows given (positions in `rows`, not indices of the mesh)."""
    bits = rows.view(U64)
    digest = _digest(bits)
    order = np.argsort(digest)
    sorted_digest = digest[order]
    start = np.r_[True, sorted_digest[1:] != sorted_digest[:-1]]
    labels = np.arange(len(rows), dtype=np.int64)
    if start.all():  # no two rows hash alike: nothing to weld
        return labels
    # Each hash run's smallest index, whatever order argsort left the run in.
    labels[order] = np.minimum.reduceat(order, np.flatnonzero(start))[np.cumsum(start) - 1]
    merged = np.flatnonzero(labels != np.arange(len(rows)))
    clash = merged[~(bits[merged] == bits[labels[merged]]).all(axis=1)]
    if clash.size:
        suspects = np.flatnonzero(np.isin(labels, labels[clash]))
        _, inverse = np.unique(rows[suspects], axis=0, return_inverse=True)
        first = np.full(len(suspects), len(rows), dtype=np.int64)
        np.minimum.at(first, inverse.ravel(), suspects)
        labels[suspects] = first[inverse.ravel()]
    return labels


# --- triangles and their connectivity ----------------------------------------------------------


def _coincident_corners(edge: Vec) -> Bool:
    """(m,) True for triangles with two corners at exactly the same position (a zero edge:
    x - y == 0 exactly when x == y, for finite floats)."""
    zero = (edge[0] == 0) & (edge[1] == 0) & (edge[2] == 0)
    degenerate: Bool = zero[0] | zero[1] | zero[2]
    return degenerate


def _triangle_directions(mesh: _Mesh) -> tuple[Vec, Vec, Signs]:
    """Per triangle: unit dP/du and dP/dv directions ((m,) arrays) and the handedness (m,).

    Handedness +1 where the UV determinant in the clockwise (XNA) corner order is negative,
    i.e. where the reference, run on the counter-clockwise mesh, calls the triangle
    "orientation preserving"; 0 where the determinant or a gradient is zero or not finite (the
    triangle contributes nothing). The directions are Lengyel's numerators times sign(det),
    normalized, which never divides by a tiny determinant.
    """
    q1 = each(mesh.edge, lambda e: e[0])  # p1 - p0
    q2 = each(mesh.edge, lambda e: -e[2])  # p2 - p0
    s1, s2 = mesh.u[1] - mesh.u[0], mesh.u[2] - mesh.u[0]
    t1, t2 = mesh.v[1] - mesh.v[0], mesh.v[2] - mesh.v[0]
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
    if not safe.all():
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


def _pair_edges(mesh: _Mesh, degenerate: Bool, vertex_count: int) -> Index:
    """(p, 2) pairs of half-edges that are the two sides of one edge.

    Half-edge c runs from corner c to the next corner of its face (between welded vertices).
    It pairs with a half-edge of another non-degenerate triangle running the other way between
    the same two vertices: for each vertex pair, the k-th half-edge of one direction (in face
    order) with the k-th of the other, which is what the reference's greedy pairing gives.
    """
    start, end = mesh.welded.ravel(), mesh.welded[_NEXT].ravel()
    keys = (np.minimum(start, end) * vertex_count + np.maximum(start, end)) * 2 + (start < end)
    keys += 1  # 0 is for the half-edges of degenerate triangles: sorted first, never paired
    if degenerate.any():
        keys[np.tile(degenerate, 3)] = 0
    bound = 2 * vertex_count * vertex_count + 1
    order, sorted_keys = _sorted(keys, bound)
    low, high = sorted_keys[:-1], sorted_keys[1:]
    if not np.any((low == high) & (low > 0)):  # the usual case: no edge has a third side
        at = np.flatnonzero(((low & 1) == 1) & (high == low + 1))
        return np.stack([order[at], order[at + 1]], axis=1)
    # Runs of more than one: rank them in face order, as the reference does.
    by_face = _stable_order(keys[_from_order(np.arange(len(keys)), len(degenerate))], bound)
    order = _from_order(by_face, len(degenerate))
    sorted_keys = keys[order]
    first = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
    length = np.diff(np.r_[first, len(keys)])
    run_key = sorted_keys[first]
    # A run of one direction (odd key) directly followed by the other direction (key + 1).
    runs = np.flatnonzero((run_key[:-1] % 2 == 1) & (run_key[1:] == run_key[:-1] + 1))
    count = np.minimum(length[runs], length[runs + 1])
    run = np.repeat(runs, count)
    rank = np.arange(len(run)) - np.repeat(np.cumsum(count) - count, count)
    return np.stack([order[first[run] + rank], order[first[run + 1] + rank]], axis=1)


def _resolve_orientation(orient: Signs, pending: Bool, pairs: Index) -> Signs:
    """Handedness for the triangles that contribute nothing, from their edge neighbours.

    Rounds of a synchronous majority vote of the neighbours already decided (ties give +1),
    until no undecided triangle has a decided neighbour; the rest stay 0 and stay alone.
    Synchronous rounds make the result independent of face order.
    """
    orient = orient.copy()
    faces = len(orient)
    across = np.full(3 * faces, -1, dtype=np.int64)
    across[pairs[:, 0]], across[pairs[:, 1]] = pairs[:, 1] % faces, pairs[:, 0] % faces
    neighbour = across.reshape(3, faces).T
    todo = np.flatnonzero(pending)
    while todo.size:
        near = neighbour[todo]
        votes = np.where(near >= 0, orient[near], 0)
        decided = (votes != 0).any(axis=1)
        if not decided.any():
            break
        orient[todo[decided]] = np.where(votes[decided].sum(axis=1) >= 0, 1, -1)
        todo = todo[~decided]
    return orient


def _corner_links(pairs: Index, orient: Signs) -> tuple[Index, Index]:
    """(3m,) each corner's neighbouring corner at the same welded vertex across the corner's
    outgoing edge (ahead) and across its incoming edge (behind); the corner itself where
    there is none. Corners link only between triangles of the same, decided handedness: that
    is what splits a vertex into groups.

    For paired half-edges h1, h2 (h2 runs back into h1's start): ahead of h1's start corner is
    h2's end corner, next(h2); behind h1's end corner next(h1) is h2's start corner, h2.
    """
    faces = len(orient)
    if not (faces and orient[0] != 0 and np.all(orient == orient[0])):
        side = orient[pairs % faces]
        pairs = pairs[(side[:, 0] != 0) & (side[:, 0] == side[:, 1])]
    one, other = pairs[:, 0], pairs[:, 1]
    # The next corner of the same face is one row down, the last row wrapping to the first.
    next_one = np.where(one >= 2 * faces, one - 2 * faces, one + faces)
    next_other = np.where(other >= 2 * faces, other - 2 * faces, other + faces)
    ahead = np.arange(3 * faces, dtype=np.int64)
    behind = ahead.copy()
    ahead[one], ahead[other] = next_other, next_one
    behind[next_one], behind[next_other] = other, one
    return ahead, behind


def _fan_groups(ahead: Index, behind: Index, mesh: _Mesh, n: int) -> tuple[Index, Index]:
    """(3m,) group id of each corner, and (G,) a corner of each group (face-order rank; the
    first corner where the group's vertex has more than one group).

    The links around a vertex form paths (a lone corner is one) and cycles. A vertex with c
    corners and at most one path is one group when a walk from the path's head, or from a
    corner of a closed fan, meets all c corners; the walks run for all vertices at once, and
    the group is the vertex. The corners of other vertices (two paths or more: mirror seams,
    bow-ties; or several closed fans) are labelled by `_walk_labels`.
    """
    vertex, faces = mesh.welded.ravel(), mesh.u.shape[1]
    corner = np.arange(ahead.size, dtype=np.int64)
    size = np.bincount(vertex, minlength=n)
    head = behind == corner
    paths = np.bincount(vertex, weights=head, minlength=n) if head.any() else np.zeros(n)
    # Any corner of a closed fan can start its walk: whichever one the repeated-index
    # assignment keeps. Where a vertex is one group, its corners all get its space, so which
    # corner stands for the group's first one does not change the output.
    seed = np.zeros(n, dtype=np.int64)
    seed[vertex] = corner
    heads = np.flatnonzero(head)
    if heads.size:  # on a closed, consistently oriented mesh every corner is linked both ways
        lone = heads[paths[vertex[heads]] == 1]
        seed[vertex[lone]] = lone
    walked = np.flatnonzero((paths <= 1) & (size > 0))
    whole = np.zeros(n, dtype=np.bool_)
    whole[walked[_walk_lengths(ahead, seed[walked]) == size[walked]]] = True
    label = np.zeros(n, dtype=np.int64)
    label[whole] = np.arange(np.count_nonzero(whole))
    group = label[vertex]
    first = rank(seed[whole], faces)
    rest = np.zeros(0, dtype=np.int64)
    if not np.all(whole | (size == 0)):
        rest = np.flatnonzero(~whole[vertex])
    if rest.size:
        smallest = _walk_labels(
            ahead, behind, rest, rank(rest, faces), int(size[vertex[rest]].max())
        )
        unique, inverse = np.unique(smallest, return_inverse=True)
        group[rest] = len(first) + inverse.ravel()
        first = np.concatenate([first, unique])
    return group, first


def _walk_lengths(ahead: Index, seeds: Index) -> Index:
    """Corners met following `ahead` from each seed until a path ends or the fan closes."""
    count = np.ones(len(seeds), dtype=np.int64)
    at, start, live = seeds, seeds, np.arange(len(seeds))
    while live.size:
        step = ahead[at]
        going = (step != at) & (step != start)
        live, at, start = live[going], step[going], start[going]
        count[live] += 1
    return count


def _walk_labels(ahead: Index, behind: Index, corners: Index, ranks: Index, size: int) -> Index:
    """For `corners` (all the corners of their vertices, at most `size` at one; `ranks` their
    face-order ranks), the smallest rank in each one's group, by pointer doubling along ahead
    and behind, ceil(log2 size) rounds each way."""
    local = np.full(ahead.size, -1, dtype=np.int64)
    local[corners] = np.arange(len(corners))
    best = ranks
    for step in (ahead, behind):
        jump = local[step[corners]]
        label = ranks
        for _ in range(int(np.ceil(np.log2(max(size, 2))))):
            label = np.minimum(label, label[jump])
            jump = jump[jump]
        best = np.minimum(best, label)
    return best


# --- per-corner contributions ------------------------------------------------------------------


def _corners(
    mesh: _Mesh, du: Vec, dv: Vec, sign: Signs, good: Bool, group: Index, first: Index, nrm: F64
) -> Corners:
    """The per-corner quantities of a mesh whose groups are known.

    The corner-angle weights are computed in float32 (relative error about 1e-7, far below
    what a weight needs; the reference computes them in float32 too), which halves the memory
    traffic of the largest arrays; directions and sums stay float64. Angles do not depend on
    scale, so the edges are first scaled by a power of two (exactly) that brings the largest
    to about 1: products of float32 edges then neither overflow nor underflow for meshes from
    1e-300 to 1e300 across.
    """
    largest = max(max(float(e.max(initial=0.0)), -float(e.min(initial=0.0))) for e in mesh.edge)
    exponent = int(np.frexp(largest)[1]) if largest > 0 else 0
    if abs(exponent) < 60:  # float32 holds the edges: cast, then scale exactly in float32
        edge = each(mesh.edge, lambda e: e.astype(np.float32))
        for e in edge:
            e *= np.float32(2.0**-exponent)
    else:
        edge = each(mesh.edge, lambda e: (e * 2.0**-exponent).astype(np.float32))
    angle = _corner_angles(edge, mesh.n)
    # |du projected| = sqrt(1 - (n.du)^2) for unit du and n; factored for accuracy near 1.
    along = _dot(mesh.n, each(du, lambda d: d.astype(np.float32)))
    projected = np.sqrt(np.maximum((1.0 - along) * (1.0 + along), 0.0, dtype=np.float32))
    usable = (projected > tol.tangent_parallel_rel) & good
    weight = np.divide(angle, projected, out=np.zeros_like(angle), where=usable)
    roots = _from_order(first, len(good))
    return Corners(mesh.n, angle, weight, du, dv, good, group, sign, mesh.vertex.ravel(),
                    first, roots, nrm)  # fmt: skip


def _corner_angles(edge: Vec, n: Vec) -> F32:
    """(3, m) angle at each corner between its two edges projected onto the normal's plane.

    With a = previous - this and b = next - this, projecting leaves n.(a x b) unchanged and
    turns a.b into a.b - (n.a)(n.b); a x b is the same at the three corners of a triangle.
    atan2 keeps sharp and flat corners accurate where acos(dot) loses half the digits. An
    edge along the normal projects to zero; the reference then takes the cosine as 0 (it does
    not normalize a zero vector), so such a corner weighs pi/2, here too.
    """
    before = each(edge, lambda e: e[_PREV])  # edge i - 1: corner i - 1 -> i
    face = _cross3(each(before, lambda e: -e[0]), each(edge, lambda e: e[0]))
    across = np.abs(_dot(n, face))
    along = _dot(n, before) * _dot(n, edge) - _dot(before, edge)
    angle: F32 = np.arctan2(across, along)
    flat = np.flatnonzero(across.ravel() == 0)  # candidates: both vanish for a zero edge
    np.put(angle, flat[along.ravel()[flat] == 0], np.float32(np.pi / 2))
    return angle


# --- degenerate triangles, shared axis frames and output vertices --------------------------------


def _copy_for_degenerate(spaces: Spaces, mesh: _Mesh, bad: Bool) -> Index:
    """(3m,) each corner's space, where corners of degenerate triangles (`bad`, per corner)
    take the space of the first other corner (in face order) at their welded vertex, as in the
    reference; with none, they keep their own (a lone, empty group: the axis fallback)."""
    space = spaces.of_corner
    if not bad.any():
        return space
    welded, faces = mesh.welded.ravel(), len(space) // 3
    first = np.full(int(welded.max()) + 1, len(space), dtype=np.int64)
    others = np.flatnonzero(~bad)
    np.minimum.at(first, welded[others], rank(others, faces))
    copying = np.flatnonzero(bad & (first[welded] < len(space)))
    copied = space[_from_order(first[welded[copying]], faces)]
    spaces.first[space[copying]] = len(space)  # their own lone spaces are left unused
    np.minimum.at(spaces.first, copied, rank(copying, faces))
    space = space.copy()
    space[copying] = copied
    return space


def _share_axis_frames(spaces: Spaces, space: Index, faces: int) -> Index:
    """Corners whose frame is the axis frame take one of two shared spaces (w = -1, and w = +1,
    the last row, which unreferenced vertices get too): the frame depends only on the normal
    and w, so the corners of a vertex that have it need one output vertex, not one each."""
    axis_rows = (np.zeros((2, 3)), np.array([-1.0, 1.0]), np.full(2, AXIS), np.zeros(2, bool))
    append_space(spaces, *axis_rows, np.full(2, len(space)))
    corners = np.flatnonzero(spaces.kind[space] == AXIS)
    if not corners.size:
        return space
    shared = len(spaces.sign) - 2 + (spaces.sign[space[corners]] > 0)
    spaces.first[space[corners]] = len(space)
    np.minimum.at(spaces.first, shared, rank(corners, faces))
    space = space.copy()
    space[corners] = shared
    return space


@record(frozen=True, slots=True)
class _Output:
    # Output vertices: source (k,) the input vertex and space (k,) the tangent space each
    # stands for, faces (m, 3) the corners re-indexed to them.
    source: Index
    space: Index
    faces: Index


def _output_vertices(mesh: _Mesh, tri: Index, space: Index, first: Index, n: int) -> _Output:
    """One output vertex per distinct (input vertex, tangent space) among the corners.

    Input vertex v keeps index v for the space of its first corner (in face order); its other
    spaces become vertices n, n + 1, ... in the order of their first corners. Unreferenced
    vertices get the last space (the axis frame with w = +1, see `_share_axis_frames`).
    `first` holds the face-order rank of each space's first corner.
    """
    corners, spaces = len(space), len(first)
    vertex, by_rank = mesh.vertex.ravel(), tri.ravel()
    if np.array_equal(vertex, by_rank[np.minimum(first[space], corners - 1)]):
        key = space  # the usual case: each space lies at one input vertex
    else:
        keys = vertex * spaces + space
        order = _stable_order(keys, n * spaces)
        sorted_keys = keys[order]
        start = np.r_[True, sorted_keys[1:] != sorted_keys[:-1]]
        key = np.zeros(corners, dtype=np.int64)
        key[order] = np.cumsum(start) - 1
        first = np.minimum.reduceat(rank(order, len(tri)), np.flatnonzero(start))
    used = first < corners
    first = first[used]
    key = (np.cumsum(used) - 1)[key]
    key_vertex = by_rank[first]
    earliest = np.full(n, corners, dtype=np.int64)
    np.minimum.at(earliest, key_vertex, first)
    extra = np.flatnonzero(earliest[key_vertex] != first)
    extra = extra[np.argsort(first[extra], kind="stable")]
    index = key_vertex.copy()
    index[extra] = n + np.arange(len(extra))
    source = np.concatenate([np.arange(n), key_vertex[extra]])
    out_space = np.full(len(source), spaces - 1, dtype=np.int64)
    out_space[index] = space[_from_order(first, len(tri))]
    faces = np.ascontiguousarray(index[key].reshape(3, -1).T)
    return _Output(source, out_space, faces)


def _result(out: _Output, spaces: Spaces, nrm: F64, report: dict[str, int]) -> TangentFrames:
    """The `TangentFrames` of the output vertices, from their spaces (axis frames made here)."""
    normal = nrm if len(out.source) == len(nrm) else nrm[out.source]
    kind = spaces.kind[out.space]
    tangent = spaces.tangent[out.space]
    axis = np.flatnonzero(kind == AXIS)
    tangent[axis] = fallback_tangents(normal[axis])
    sign = spaces.sign[out.space]
    cancelled = spaces.cancelled[out.space]
    counts = {name: int(np.count_nonzero(kind == k)) for k, name in _KIND_NAMES.items()}
    report = {**report, **counts, "fallback_axis": len(axis), "cancelled": int(cancelled.sum())}
    return TangentFrames(
        tangents=tangent.astype(np.float32),
        binormals=(sign[:, None] * cross_rows(normal, tangent)).astype(np.float32),
        handedness=sign.astype(np.float32),
        normals=normal.astype(np.float32),
        fallback=kind != REGULAR,
        cancelled=cancelled,
        source=out.source,
        faces=out.faces,
        report=report,
    )
