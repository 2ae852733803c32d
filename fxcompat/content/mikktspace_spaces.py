"""Tangent spaces of MikkTSpace mode: the sums, sub-groups and fallbacks (see `mikktspace`).

`mikktspace.mikktspace_frames` groups the corners; this module turns the groups into tangent
spaces. Each group's angle-weighted sum of projected unit dP/du is its space, unless two of its
members are exactly opposite (then each corner leaves its opposite members out, the reference's
sub-groups) or the sum is unusable (then the fallbacks: equal weights, the binormal, the axis
frame). Shapes follow `mikktspace`: per corner (3, m), per face (m,), flat corners i m + f.
Only `mikktspace` uses it; its names are public to that module, not to the package.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fxcompat.content.frames import (
    F64,
    Bool,
    Index,
    cross_rows,
    fallback_tangents,
    per_vertex_sums,
    unit_rows,
)
from fxcompat.content.tol import tol
from fxcompat.records import record

U64 = np.uint64
F32 = NDArray[np.float32]
Hashes = NDArray[np.uint64]
Signs = NDArray[np.int8]  # handedness per triangle or corner: +1, -1, or 0 (none yet)
Kinds = NDArray[np.int8]  # frame kind per tangent space: REGULAR ... AXIS
Vec = tuple[NDArray[Any], NDArray[Any], NDArray[Any]]  # x, y, z arrays of one shape

# Frame kinds of a tangent space: the reference's frame, then the fallbacks in the order tried.
REGULAR, UNWEIGHTED, BINORMAL, AXIS = 0, 1, 2, 3


def mix64(values: Hashes) -> Hashes:
    """splitmix64's finalizer: a well-spread 64-bit hash of each value (wrapping arithmetic)."""
    z = values ^ (values >> U64(30))
    z = z * U64(0xBF58476D1CE4E5B9)
    z = z ^ (z >> U64(27))
    z = z * U64(0x94D049BB133111EB)
    hashed: Hashes = z ^ (z >> U64(31))
    return hashed


def rank(corners: Index, faces: int) -> Index:
    """Face-order rank 3f + i of flat corners i m + f (m = `faces`): the order the reference
    meets corners in, which decides its representatives and the numbering of split vertices."""
    ranks: Index = 3 * (corners % faces) + corners // faces
    return ranks


def vertex_of(faces: Index, corners: Index) -> Index:
    """Input vertex of flat corners i m + f of the (m, 3) `faces`."""
    m = max(len(faces), 1)
    vertex: Index = faces[corners % m, corners // m]
    return vertex


def each(vector: Vec, function: Callable[[NDArray[Any]], NDArray[Any]]) -> Vec:
    """`function` applied to each component of `vector`."""
    return (function(vector[0]), function(vector[1]), function(vector[2]))


@record(frozen=True, slots=True)
class Corners:
    # What the tangent spaces are summed from. Per corner, (3, m): angle the corner angle
    # between the edges projected onto the normal plane; weight angle / |du projected| (0
    # where du is along the normal or not usable), both float32. Per triangle, (m,): du, dv its
    # unit dP/du and dP/dv directions, unprojected (float64); good True where it contributes
    # (non-zero UV area, not degenerate); sign its handedness (int8). Flat (3m,): group the
    # corner's group id. faces (m, 3) the input faces (`vertex_of` gives a corner's vertex).
    # Per group (G,): first the (face-order) rank of a corner of the group (its first one
    # where that matters, see `mikktspace._fan_groups`), roots that corner. normals (n, 3)
    # the float64 vertex normals.
    angle: F32
    weight: F32
    du: Vec
    dv: Vec
    good: Bool
    group: Index
    sign: Signs
    faces: Index
    first: Index
    roots: Index
    normals: F64


# --- tangent spaces ----------------------------------------------------------------------------


@record(slots=True)
class Spaces:
    # The distinct tangent spaces, one row each: one per group, then those that special groups
    # need (sub-groups, fallbacks), then two shared axis frames. of_corner (3m,) each corner's
    # row; tangent (s, 3) unit, or zero for AXIS (made from the normal later); sign (s,) w;
    # kind (s,) REGULAR ... AXIS; cancelled (s,) the weighted sum cancelled; first (s,) the
    # face-order rank of the first corner that has it (of one corner, for a group that is all
    # of its vertex's corners; 3m where none has it: the row is unused).
    of_corner: Index
    tangent: F64
    sign: F64
    kind: Kinds
    cancelled: Bool
    first: Index


def tangent_spaces(c: Corners) -> Spaces:
    """Sum each group's contributions; groups that need sub-groups or a fallback go through
    `_special_spaces`, which appends their spaces after the G group rows.

    The spaces take `c.group` as their `of_corner` without a copy (the caller drops the
    corners after this): `_special_spaces` reads the groups before it writes spaces there.
    """
    g, group = len(c.roots), c.group
    # The per-corner terms go through one float64 buffer, the type np.bincount sums in.
    term = np.zeros(c.weight.shape)
    weighted = np.stack([per_vertex_sums(group, _product(c.weight, d, term), g) for d in c.du], 1)
    angle_sum = per_vertex_sums(group, _product(c.angle, c.weight > 0, term), g)
    normal = c.normals[c.faces.ravel()[c.first]]  # the vertex of each group's root corner
    tangent, length = unit_rows(_project(weighted, normal))
    del weighted
    valid = length > tol.tangent_sum_rel * angle_sum
    sign = np.where(c.sign[c.roots % max(len(c.good), 1)] < 0, -1.0, 1.0)
    special = ~valid | _may_need_subgroups(c, tangent, angle_sum, length, sign, normal, term)
    del term
    kind = np.zeros(g, dtype=np.int8)
    spaces = Spaces(group, tangent, sign, kind, np.zeros(g, np.bool_), c.first.copy())
    if special.any():
        spaces.first[special] = group.size
        _special_spaces(c, np.flatnonzero(special[group]), spaces)
    return spaces


def _product(a: NDArray[Any], b: NDArray[Any], out: F64) -> F64:
    """a * b (per corner (3, m), or per corner times per face) written to `out`, flattened."""
    np.multiply(a, b, out=out)
    return out.ravel()


def _may_need_subgroups(
    c: Corners, tangent: F64, angle_sum: F64, length: F64, sign: F64, normal: F64, term: F64
) -> Bool:
    """(G,) True for groups where two members might be exactly opposite (checked one by one).

    dP/du: two opposite members of angles a and b take 2 min(a, b) off the weighted sum's
    length, so a group whose sum is longer than its angle total minus twice a lower bound of
    its smallest angle, (sum of angle^-4)^(-1/4), has none. dP/dv: directions that all point
    into the open half-plane of w (N x T) cannot be opposite; the sign of a member's
    component there is that of its unprojected dP/dv, since w (N x T) lies in that plane.
    `term` is a float64 (3, m) buffer to use.
    """
    g = len(c.roots)
    members = c.weight > 0
    with np.errstate(divide="ignore", over="ignore"):
        inverse = np.reciprocal(c.angle, out=np.zeros_like(c.angle), where=members)
        inverse *= inverse
        inverse *= inverse  # angle^-4; a tiny angle overflows to inf, making the bound 0
        term[...] = inverse
        del members, inverse
        bound = per_vertex_sums(c.group, term.ravel(), g)
        smallest = np.nan_to_num(np.sqrt(np.sqrt(np.reciprocal(bound))), posinf=np.pi)
    # Members "opposite" within the cosine test still differ by up to sqrt(2 opposite_cos).
    slack = (np.sqrt(2.0 * tol.opposite_cos) + tol.tangent_sum_rel) * angle_sum
    doubt_u = ~(length > angle_sum - 2.0 * smallest + slack)  # a lone member always passes
    side = cross_rows(normal, tangent)
    side *= sign[:, None]
    group = c.group.reshape(3, -1)
    # along = dv . side per corner, in float32, summed in place; the two float32 (3, m)
    # arrays are the halves of the float64 buffer, free again.
    halves = term.reshape(-1).view(np.float32).reshape(2, *group.shape)
    along, part = halves[0], halves[1]
    along[...] = 0.0
    for k, d in enumerate(c.dv):  # mode="clip": "raise" would buffer `out` (the groups fit)
        np.take(side[:, k].astype(np.float32), group, out=part, mode="clip")
        part *= d.astype(np.float32)
        along += part
    # Counted from the few members that fail (a bincount with weights would convert all).
    doubt_v = np.bincount(c.group[((along <= 0) & c.good).ravel()], minlength=g)
    flagged: Bool = doubt_u | (doubt_v > 0)
    return flagged


def _special_spaces(c: Corners, corners: Index, spaces: Spaces) -> None:
    """Spaces for the corners of groups that need sub-groups or a fallback (appended rows)."""
    group = c.group[corners]
    local = np.unique(group, return_inverse=True)[1].ravel()
    normal = c.normals[vertex_of(c.faces, corners)]
    face = corners % len(c.good)
    sign = c.sign[face]
    good = c.good[face]
    du = np.stack([d[face] for d in c.du], axis=1)
    dv = np.stack([d[face] for d in c.dv], axis=1)
    sums = _member_sums(c, corners, normal, du, dv, good)
    totals = np.stack([per_vertex_sums(local, s, local.max() + 1) for s in sums.T], axis=1)[local]
    pairs = [_opposite_pairs(unit_rows(_project(d, normal))[0], normal, local, good)
             for d in (du, dv)]  # fmt: skip
    left_out, digest = _left_out_sums(corners, pairs, sums)
    keys = np.stack([group.astype(U64), digest], axis=1)
    _, one, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    tangent, kind, cancelled = _fallback_chain((totals - left_out)[one], normal[one], sign[one])
    first = np.full(len(one), len(c.group), dtype=np.int64)
    np.minimum.at(first, inverse, rank(corners, len(c.good)))
    spaces.of_corner[corners] = len(spaces.sign) + inverse
    append_space(spaces, tangent, np.where(sign[one] < 0, -1.0, 1.0), kind, cancelled, first)


def append_space(
    spaces: Spaces, tangent: F64, sign: F64, kind: Kinds, cancelled: Bool, first: Index
) -> None:
    spaces.tangent = np.concatenate([spaces.tangent, tangent])
    spaces.sign = np.concatenate([spaces.sign, sign])
    spaces.kind = np.concatenate([spaces.kind, kind])
    spaces.cancelled = np.concatenate([spaces.cancelled, cancelled])
    spaces.first = np.concatenate([spaces.first, first])


def _project(vectors: F64, normal: F64) -> F64:
    """Rows of `vectors` with their component along the unit `normal` rows removed."""
    projected: F64 = vectors - normal * np.einsum("ij,ij->i", normal, vectors)[:, None]
    return projected


def _member_sums(c: Corners, corners: Index, normal: F64, du: F64, dv: F64, good: Bool) -> F64:
    """(k, 12) what each corner adds to its space: weight * dP/du, which projects to the
    angle-weighted unit projected dP/du (columns 0-2), and its angle (3); the unit projected
    dP/du (4-6) and a count (7), for the unweighted fallback; the angle-weighted unit
    projected dP/dv (8-10) and its angle (11), for the binormal fallback."""
    weight = c.weight.ravel()[corners].astype(np.float64)
    angle = c.angle.ravel()[corners].astype(np.float64)
    unit_u, length_u = unit_rows(_project(du, normal))
    unit_v, length_v = unit_rows(_project(dv, normal))
    used_u = (length_u > tol.tangent_parallel_rel) & good
    angle_v = angle * ((length_v > tol.tangent_parallel_rel) & good)
    parts: list[F64] = [
        weight[:, None] * du,
        (angle * used_u)[:, None],
        unit_u * used_u[:, None],
        used_u[:, None].astype(np.float64),
        angle_v[:, None] * unit_v,
        angle_v[:, None],
    ]
    return np.concatenate(parts, axis=1)


def _left_out_sums(
    corners: Index, pairs: list[tuple[Index, Index]], sums: F64
) -> tuple[F64, Hashes]:
    """For each corner, the sums of the group members it leaves out (exactly opposite dP/du or
    dP/dv), and a hash of that set of members (0 for none) that tells sub-groups apart."""
    one = np.concatenate([p[0] for p in pairs])
    other = np.concatenate([p[1] for p in pairs])
    if one.size:  # a member opposite in both dP/du and dP/dv is left out once
        unique = np.unique(one * len(corners) + other)
        one, other = unique // len(corners), unique % len(corners)
    columns = [per_vertex_sums(one, sums[other, k], len(corners)) for k in range(sums.shape[1])]
    digest = np.zeros(len(corners), dtype=U64)
    np.add.at(digest, one, mix64(corners[other].astype(U64) + U64(0x9E3779B97F4A7C15)))
    return np.stack(columns, axis=1), digest


def _opposite_pairs(unit: F64, normal: F64, group: Index, members: Bool) -> tuple[Index, Index]:
    """Index pairs (a, b), both orders, of members of one group with opposite directions.

    Directions are unit vectors in the plane of their group's normal. Each gets its angle phi
    in a basis of that plane; opposite directions have equal phi mod pi and lie in different
    halves. Sorting by (group, phi mod pi) puts candidates next to each other, so the check
    costs O(k log k), not a test for every pair of members.
    """
    ok = np.flatnonzero(members & (np.abs(unit).sum(axis=1) > 0))
    e1 = fallback_tangents(normal[ok])
    e2 = cross_rows(normal[ok], e1)
    phi = np.mod(np.arctan2(np.einsum("ij,ij->i", unit[ok], e2),
                            np.einsum("ij,ij->i", unit[ok], e1)), 2 * np.pi)  # fmt: skip
    half = phi >= np.pi
    line = phi - np.pi * half
    window = 2.0 * np.sqrt(2.0 * tol.opposite_cos)  # the angle the cosine test allows, twice
    wrap = line > np.pi - window  # also compare with the directions just above 0
    index = np.concatenate([ok, ok[wrap]])
    line = np.concatenate([line, line[wrap] - np.pi])
    half = np.concatenate([half, ~half[wrap]])
    order = np.lexsort((line, group[index]))
    found = [np.zeros((2, 0), dtype=np.int64)]
    for offset in range(1, len(order)):
        a, b = order[:-offset], order[offset:]
        close = (group[index[a]] == group[index[b]]) & (line[b] - line[a] <= window)
        if not close.any():
            break
        pick = close & (half[a] != half[b])
        a, b = index[a[pick]], index[b[pick]]
        opposite = np.einsum("ij,ij->i", unit[a], unit[b]) <= -1.0 + tol.opposite_cos
        found.append(np.stack([a[opposite], b[opposite]]))
    both = np.concatenate(found, axis=1)
    return np.concatenate([both[0], both[1]]), np.concatenate([both[1], both[0]])


def _fallback_chain(sums: F64, normal: F64, sign: Signs) -> tuple[F64, Kinds, Bool]:
    """Tangent, kind and cancelled flag of spaces from their member sums (see _member_sums).

    The reference's angle-weighted sum where it is usable, else the unweighted sum of the
    directions (every corner angle zero), else T = w * normalize(B x N) from the binormal sum
    (dP/du along the normal), else the axis frame (left zero here, made from the normal).
    """
    w = np.where(sign < 0, -1.0, 1.0)
    weighted, length_w = unit_rows(_project(sums[:, 0:3], normal))
    unweighted, length_1 = unit_rows(_project(sums[:, 4:7], normal))
    binormal, length_b = unit_rows(_project(sums[:, 8:11], normal))
    from_binormal, _ = unit_rows(w[:, None] * cross_rows(binormal, normal))
    ok_w = length_w > tol.tangent_sum_rel * sums[:, 3]
    ok_1 = length_1 > tol.tangent_sum_rel * sums[:, 7]
    ok_b = length_b > tol.tangent_sum_rel * sums[:, 11]
    kind = np.select([ok_w, ok_1, ok_b], [REGULAR, UNWEIGHTED, BINORMAL], AXIS)
    choices = [weighted, unweighted, from_binormal]
    tangent = np.select([ok_w[:, None], ok_1[:, None], ok_b[:, None]], choices, 0.0)
    cancelled: Bool = ~ok_w & (sums[:, 3] > 0)
    return tangent, kind.astype(np.int8), cancelled
