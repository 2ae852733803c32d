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

Memory: the per-corner geometry (edges, directions, corner angles; `mikktspace_geometry.py`)
is computed in blocks of faces, so only its results are full-size; indices stay int64 (numpy
converts smaller index arrays to int64 on every gather and scatter); the arrays of one step are
dropped before the next one's are made. A million triangles need about 220 bytes each at the
peak, the result included (`bench/tangents.py` measures it).
"""

from __future__ import annotations

import numpy as np

from fxcompat.content.frames import F64, Bool, Index, TangentFrames, cross_rows, fallback_tangents
from fxcompat.content.mikktspace_geometry import NEXT, Geometry, geometry
from fxcompat.content.mikktspace_spaces import (
    AXIS,
    BINORMAL,
    REGULAR,
    U64,
    UNWEIGHTED,
    Corners,
    Hashes,
    Signs,
    Spaces,
    append_space,
    mix64,
    rank,
    tangent_spaces,
)
from fxcompat.records import record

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
    labels = _weld(pos, nrm, uv)
    geo = geometry(pos, nrm, uv, tri)
    orient, degenerate, zero_uv = geo.orient, geo.degenerate, geo.zero_uv
    good = orient != 0  # the triangles that contribute (decided before any handedness is lent)
    welded = np.take(labels, tri.T)  # (3, m) weld label of each corner's vertex
    one, other = _pair_edges(welded, degenerate, len(pos))
    if zero_uv.any():
        orient = _resolve_orientation(orient, zero_uv, one, other)
    ahead, head = _corner_links(one, other, orient)
    del one, other
    group, first = _fan_groups(ahead, head, welded, len(pos))
    del ahead, head, welded
    corners = _corners(geo, orient, good, group, first, tri, nrm)
    del geo, group  # the corners own them now, and the spaces the groups
    spaces = tangent_spaces(corners)
    del corners
    space = _copy_for_degenerate(spaces, labels, tri, degenerate)
    space, shared = _share_axis_frames(spaces, space, len(tri))
    # Without welds across input vertices or shared axis frames, each space lies at one vertex.
    apart = not shared and np.array_equal(labels, np.arange(len(pos)))
    out = _output_vertices(tri, space, spaces.first, len(pos), apart)
    del space
    report = {
        **report,
        "zero_uv_area_triangles": int(zero_uv.sum()),
        "degenerate_triangles": int(degenerate.sum()),
        "split_vertices": len(out.source) - len(pos),
    }
    return _result(out, spaces, nrm, report)


# --- sorting and welding -----------------------------------------------------------------------


def _from_order(order: Index, faces: int) -> Index:
    """Flat corner index i m + f of the corners with face-order rank 3f + i."""
    flat: Index = (order % 3) * faces + order // 3
    return flat


def _stable_order(keys: Index, bound: int) -> Index:
    """np.argsort(keys, kind="stable") for int64 keys in [0, bound) (`keys` is consumed)."""
    return _sorted(keys, bound)[0]


def _sorted(keys: Index, bound: int) -> tuple[Index, Index]:
    """The stable sorting order of int64 `keys` in [0, bound), and the sorted keys.

    Packing each position into the key's low bits and sorting values is several times faster
    than numpy's stable argsort; where the packed value would overflow, argsort is used. The
    packing and sorting are done in `keys` itself, which becomes the sorted keys.
    """
    bits = max(len(keys) - 1, 1).bit_length()
    if bound < 2 ** (63 - bits):
        keys <<= bits
        keys |= np.arange(len(keys))
        keys.sort()
        order = keys & ((1 << bits) - 1)
        keys >>= bits
        return order, keys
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
    """Indices of the rows whose hash equals another row's (every equal row among them), in
    increasing order.

    Sorting the hashes (not an argsort) finds the repeated ones; a bitmap of their low bits
    picks the few rows that may have one, which are then checked exactly.
    """
    none = np.zeros(0, dtype=np.int64)
    if len(rows) < 2:
        return none
    digest = _digest(np.ascontiguousarray(rows).view(U64))
    sorted_digest = np.sort(digest)
    repeated = sorted_digest[1:][sorted_digest[1:] == sorted_digest[:-1]]
    if not repeated.size:
        return none
    repeated = repeated[np.r_[True, repeated[1:] != repeated[:-1]]]
    mask = U64((1 << (8 * len(repeated)).bit_length()) - 1)  # at most 1/8 of it set
    bitmap = np.zeros(int(mask) + 1, dtype=np.bool_)
    bitmap[repeated & mask] = True
    maybe = np.flatnonzero(bitmap[digest & mask])
    at = np.minimum(np.searchsorted(repeated, digest[maybe]), len(repeated) - 1)
    colliding: Index = maybe[repeated[at] == digest[maybe]]
    return colliding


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


# --- connectivity ------------------------------------------------------------------------------


def _pair_edges(welded: Index, degenerate: Bool, vertex_count: int) -> tuple[Index, Index]:
    """The pairs of half-edges that are the two sides of one edge, as two arrays (one, other).

    Half-edge c runs from corner c to the next corner of its face (between welded vertices,
    `welded` (3, m)). It pairs with a half-edge of another non-degenerate triangle running the
    other way between the same two vertices: for each vertex pair, the k-th half-edge of one
    direction (in face order) with the k-th of the other, which is what the reference's greedy
    pairing gives.
    """
    bound = 2 * vertex_count * vertex_count + 2
    order, keys = _sorted(_edge_keys(welded, degenerate, vertex_count), bound)
    skip = 3 * int(np.count_nonzero(degenerate))  # their keys, 0, are sorted first
    if not np.any(keys[skip:-1] == keys[skip + 1 :]):  # the usual case: no edge has a third side
        keys >>= 1  # now the two sides of an edge have equal keys, next to each other
        at = skip + np.flatnonzero(keys[skip:-1] == keys[skip + 1 :])
        del keys
        return order[at], order[at + 1]
    # Runs of more than one: rank them in face order, as the reference does.
    del order, keys
    keys = _edge_keys(welded, degenerate, vertex_count)
    by_face = _stable_order(keys[_from_order(np.arange(len(keys)), len(degenerate))], bound)
    order = _from_order(by_face, len(degenerate))
    sorted_keys = keys[order]
    first = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
    length = np.diff(np.r_[first, len(keys)])
    run_key = sorted_keys[first]
    # A run of one direction (even key) directly followed by the other direction (key + 1).
    low, high = run_key[:-1], run_key[1:]
    runs = np.flatnonzero((low % 2 == 0) & (low > 0) & (high == low + 1))
    count = np.minimum(length[runs], length[runs + 1])
    run = np.repeat(runs, count)
    rank = np.arange(len(run)) - np.repeat(np.cumsum(count) - count, count)
    return order[first[run] + rank], order[first[run + 1] + rank]


def _edge_keys(welded: Index, degenerate: Bool, vertex_count: int) -> Index:
    """(3m,) key of each half-edge: 2 (vertex pair) + 2 + direction (1 from the smaller
    vertex), so the two sides of an edge differ only in the last bit; 0 for the half-edges of
    degenerate triangles (sorted first, never paired). Built row by row in place, so its only
    temporaries are (m,)."""
    keys = np.zeros(welded.shape, dtype=np.int64)
    for i, row in enumerate(keys):
        start, end = welded[i], welded[NEXT[i]]
        np.minimum(start, end, out=row)
        row *= vertex_count
        row += np.maximum(start, end)
        row *= 2
        row += start < end
        row += 2
    if degenerate.any():
        keys[:, degenerate] = 0
    return keys.ravel()


def _resolve_orientation(orient: Signs, pending: Bool, one: Index, other: Index) -> Signs:
    """Handedness for the triangles that contribute nothing, from their edge neighbours
    (`one`, `other`: the paired half-edges).

    Rounds of a synchronous majority vote of the neighbours already decided (ties give +1),
    until no undecided triangle has a decided neighbour; the rest stay 0 and stay alone.
    Synchronous rounds make the result independent of face order.
    """
    orient = orient.copy()
    faces = len(orient)
    across = np.full(3 * faces, -1, dtype=np.int64)
    across[one], across[other] = other % faces, one % faces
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


def _corner_links(one: Index, other: Index, orient: Signs) -> tuple[Index, Bool]:
    """(3m,) each corner's neighbouring corner at the same welded vertex across the corner's
    outgoing edge (ahead; the corner itself where there is none), and (3m,) True for the
    corners no other corner links to (the heads of paths; `_behind` gives the links back).
    Corners link only between triangles of the same, decided handedness: that is what splits
    a vertex into groups.

    For paired half-edges h1, h2 (h2 runs back into h1's start): ahead of h1's start corner is
    h2's end corner, next(h2); behind h1's end corner next(h1) is h2's start corner, h2.
    """
    faces = len(orient)
    if not (faces and orient[0] != 0 and np.all(orient == orient[0])):
        side_one, side_other = orient[one % faces], orient[other % faces]
        keep = (side_one != 0) & (side_one == side_other)
        one, other = one[keep], other[keep]
    next_one, next_other = _next_corner(one, faces), _next_corner(other, faces)
    ahead = np.arange(3 * faces, dtype=np.int64)
    ahead[one], ahead[other] = next_other, next_one
    head = np.ones(3 * faces, dtype=np.bool_)
    head[next_one], head[next_other] = False, False
    return ahead, head


def _next_corner(corner: Index, faces: int) -> Index:
    """The next corner of the same face: one row down, the last row wrapping to the first."""
    following: Index = np.where(corner >= 2 * faces, corner - 2 * faces, corner + faces)
    return following


def _behind(ahead: Index) -> Index:
    """The inverse links of `ahead`: the corner linking to each corner (itself where none).
    Distinct corners never link to one corner (each half-edge has at most one partner)."""
    behind = np.arange(ahead.size, dtype=np.int64)
    linked = np.flatnonzero(ahead != behind)
    behind[ahead[linked]] = linked
    return behind


def _fan_groups(ahead: Index, head: Bool, welded: Index, n: int) -> tuple[Index, Index]:
    """(3m,) group id of each corner, and (G,) a corner of each group (face-order rank; the
    first corner where the group's vertex has more than one group).

    The links around a vertex form paths (a lone corner is one) and cycles. A vertex with c
    corners and at most one path is one group when a walk from the path's head, or from a
    corner of a closed fan, meets all c corners; the walks run for all vertices at once, and
    the group is the vertex. The corners of other vertices (two paths or more: mirror seams,
    bow-ties; or several closed fans) are labelled by `_walk_labels`.
    """
    vertex, faces = welded.ravel(), welded.shape[1]
    size = np.bincount(vertex, minlength=n)
    heads = np.flatnonzero(head)
    paths = np.bincount(vertex[heads], minlength=n)
    # Any corner of a closed fan can start its walk: whichever one the repeated-index
    # assignment keeps. Where a vertex is one group, its corners all get its space, so which
    # corner stands for the group's first one does not change the output.
    seed = np.zeros(n, dtype=np.int64)
    seed[vertex] = np.arange(ahead.size, dtype=np.int64)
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
            ahead, _behind(ahead), rest, rank(rest, faces), int(size[vertex[rest]].max())
        )
        unique, inverse = np.unique(smallest, return_inverse=True)
        group[rest] = len(first) + inverse.ravel()
        first = np.concatenate([first, unique])
    return group, first


def _walk_lengths(ahead: Index, seeds: Index) -> Index:
    """Corners met following `ahead` from each seed until a path ends or the fan closes."""
    count = np.ones(len(seeds), dtype=np.int64)
    at, start, live = seeds, seeds, np.arange(len(seeds))
    steps = 1
    while live.size:
        step = ahead[at]
        going = (step != at) & (step != start)
        count[live[~going]] = steps  # the walks that end here (cheaper than adding to all)
        live, at, start = live[going], step[going], start[going]
        steps += 1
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


def _corners(
    geometry: Geometry,
    orient: Signs,
    good: Bool,
    group: Index,
    first: Index,
    tri: Index,
    nrm: F64,
) -> Corners:
    """The per-corner quantities of a mesh whose groups are known (`orient` the handedness
    after the triangles that contribute nothing took their neighbours')."""
    g = geometry
    roots = _from_order(first, len(good))
    return Corners(g.angle, g.weight, g.du, g.dv, good, group, orient, tri, first, roots, nrm)


# --- degenerate triangles, shared axis frames and output vertices --------------------------------


def _copy_for_degenerate(spaces: Spaces, labels: Index, tri: Index, degenerate: Bool) -> Index:
    """(3m,) each corner's space, where corners of degenerate triangles take the space of the
    first other corner (in face order) at their welded vertex (`labels` (n,) the weld labels),
    as in the reference; with none, they keep their own (a lone, empty group: the axis
    fallback)."""
    space = spaces.of_corner
    if not degenerate.any():
        return space
    welded, faces = np.take(labels, tri.T).ravel(), len(tri)
    bad = np.tile(degenerate, 3)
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


def _share_axis_frames(spaces: Spaces, space: Index, faces: int) -> tuple[Index, bool]:
    """Corners whose frame is the axis frame take one of two shared spaces (w = -1, and w = +1,
    the last row, which unreferenced vertices get too): the frame depends only on the normal
    and w, so the corners of a vertex that have it need one output vertex, not one each.
    Returns each corner's space and whether any corner took a shared one."""
    axis = spaces.kind == AXIS
    axis_rows = (np.zeros((2, 3)), np.array([-1.0, 1.0]), np.full(2, AXIS, dtype=np.int8),
                 np.zeros(2, bool))  # fmt: skip
    append_space(spaces, *axis_rows, np.full(2, len(space)))
    if not axis.any():
        return space, False
    corners = np.flatnonzero(axis[space])
    if not corners.size:
        return space, False
    shared = len(spaces.sign) - 2 + (spaces.sign[space[corners]] > 0)
    spaces.first[space[corners]] = len(space)
    np.minimum.at(spaces.first, shared, rank(corners, faces))
    space = space.copy()
    space[corners] = shared
    return space, True


@record(frozen=True, slots=True)
class _Output:
    # Output vertices: source (k,) the input vertex and space (k,) the tangent space each
    # stands for, faces (m, 3) the corners re-indexed to them.
    source: Index
    space: Index
    faces: Index


def _output_vertices(tri: Index, space: Index, first: Index, n: int, apart: bool) -> _Output:
    """One output vertex per distinct (input vertex, tangent space) among the corners.

    Input vertex v keeps index v for the space of its first corner (in face order); its other
    spaces become vertices n, n + 1, ... in the order of their first corners. Unreferenced
    vertices get the last space (the axis frame with w = +1, see `_share_axis_frames`).
    `first` holds the face-order rank of each space's first corner; `apart` True says that
    each space lies at one input vertex (otherwise that is checked).
    """
    corners, spaces = len(space), len(first)
    by_rank = tri.ravel()
    if apart or corners == 0 or _one_vertex_each(tri, space, first):  # the usual case
        key = space
    else:
        keys = tri.T.ravel() * spaces + space
        order, sorted_keys = _sorted(keys, n * spaces)
        start = np.r_[True, sorted_keys[1:] != sorted_keys[:-1]]
        key = np.zeros(corners, dtype=np.int64)
        key[order] = np.cumsum(start) - 1
        first = np.minimum.reduceat(rank(order, len(tri)), np.flatnonzero(start))
    used = first < corners
    first = first[used]
    remap = np.cumsum(used) - 1  # key -> used key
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
    faces = np.zeros((0, 3), dtype=np.int64)
    if corners:  # taking from the transposed keys writes (m, 3) faces directly
        faces = np.take(index[remap], key.reshape(3, -1).T)
    return _Output(source, out_space, faces)


def _one_vertex_each(tri: Index, space: Index, first: Index) -> bool:
    """Whether every corner lies at the input vertex of its space's first corner."""
    owner = tri.ravel()[np.minimum(first, len(space) - 1)]
    return np.array_equal(tri.T, np.take(owner, space.reshape(3, -1)))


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
