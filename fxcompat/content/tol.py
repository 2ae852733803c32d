"""Tolerances of the content pipeline, in one frozen `tol` object.

Every threshold that decides whether a normal, a tangent sum or a fallback axis is usable lives
here, with the reason for its value, so that tests and callers can refer to the same numbers and
nothing in `mesh.py`, `tangents.py` or `textures.py` hides a magic constant.
"""

from __future__ import annotations

from fxcompat.records import record


@record(frozen=True, slots=True)
class ContentTolerances:
    # Relative cancellation test for a vertex's tangent sum: the sum counts as degenerate when
    # |sum T| <= tangent_sum_rel * sum |T_i|. Relative, so it does not depend on the mesh's
    # position or UV scale (an absolute test fires on tiny meshes and misses big ones). Inputs
    # are float32, whose rounding (~6e-8 per coordinate) can leave a residual of roughly 1e-7 of
    # the terms at a welded pole or a shared mirror seam; below 1e-6 the direction of the sum is
    # set by that rounding, not by the geometry.
    tangent_sum_rel: float = 1e-6

    # Gram-Schmidt test: the tangent is parallel to the normal when the part of the sum that is
    # left after removing its normal component is at most this fraction of the sum's length.
    # Same reasoning as tangent_sum_rel: what remains below it is rounding noise.
    tangent_parallel_rel: float = 1e-6

    # Relative cancellation test for a vertex's summed face normals (a flat sheet seen from both
    # sides, or faces with zero area), as for the tangent sum.
    normal_sum_rel: float = 1e-6

    # An input normal shorter than this (or not finite) is treated as missing. Normals are unit
    # vectors by contract, so this is absolute: a file normal of length 1e-6 is broken data, and
    # normalizing it would only amplify its rounding error.
    normal_min_length: float = 1e-6

    # Fallback axes: N x X is used unless its length (= sin of the angle between N and X) is
    # below this, then N x Y. Normalizing a shorter cross product would amplify N's rounding.
    fallback_axis_min: float = 1e-6

    # MikkTSpace's sub-groups: two members of a group are "exactly opposite" when the cosine of
    # their projected directions is at most -1 + opposite_cos. The reference tests cos > -1 in
    # float32, where every cosine within 2**-25 (3e-8) of -1 rounds to -1 (directions within
    # 2.4e-4 rad of opposite); the same bound keeps its splits, and only at such singular
    # points (a welded pole with an even number of segments) does it split at all.
    opposite_cos: float = 3e-8

    # Length check used by tests and assertions on returned unit vectors (float32 outputs are
    # unit to about 1e-7, so 1e-6 leaves a margin of ten).
    unit_length: float = 1e-6


tol = ContentTolerances()
