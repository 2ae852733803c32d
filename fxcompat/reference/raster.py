"""Triangle setup and rasterization by D3D10's rules, vectorized over triangles and quads.

From the vertex shader's clip-space positions (D3D's: visible where -w <= x, y <= w and
0 <= z <= w) this module clips every triangle against the six frustum planes (in clip space,
so the near plane z = 0 cuts triangles that reach behind the eye), divides by w, maps to the
viewport with y down (image row 0 is the top, as the GL path gives), snaps vertices to 1/256
pixel (GPUs' 8 subpixel bits), culls by screen winding (D3D's clockwise front; `cull` names
the winding culled as `PassStates` does after its y flip: 'back' culls counter-clockwise),
and covers a pixel when its centre (x + 0.5, y + 0.5) lies inside the triangle, or exactly on
a top or left edge (D3D's top-left rule, exact in integer edge functions).

Fragments come out in 2x2 quads aligned to even pixels, every quad that holds at least one
covered pixel with all four lanes (the uncovered ones are helper lanes: shaded for derivatives,
never written), in batches of bounded size. Each lane carries its triangle's barycentric
weights: `screen` (linear in screen space: depth, noperspective) and `weights` (perspective-
correct), both relative to the original, unclipped triangle's three vertices, so attributes
interpolate from the vertex shader's outputs directly.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from fxcompat.records import record
from fxcompat.reference.values import NDArray

SUBPIXEL = 256  # vertex positions snap to 1/256 pixel
MAX_POLYGON = 9  # a triangle clipped by six planes has at most 9 vertices
BATCH_QUADS = 1 << 15  # quads shaded per pixel-shader run (x4 lanes)

# Clip-space planes, inside where dot(plane, position) >= 0: x >= -w, x <= w, y >= -w,
# y <= w, z >= 0 (D3D's near plane), z <= w.
_PLANES = np.array(
    [[1, 0, 0, 1], [-1, 0, 0, 1], [0, 1, 0, 1], [0, -1, 0, 1], [0, 0, 1, 0], [0, 0, -1, 1]],
    dtype=np.float64,
)
_QUAD_X = np.array([0, 1, 0, 1])
_QUAD_Y = np.array([0, 0, 1, 1])


@record(frozen=True)
class Setup:
    # S screen triangles, each from one original triangle `source` (ordered as drawn), with
    # vertices in clockwise order after culling: `fixed` (S, 3, 2) int64 positions in 1/256
    # pixel (which decide coverage); `screen` (S, 3, 2) the exact positions in pixels (which
    # attributes interpolate over); `depth` (S, 3) z/w; `inv_w` (S, 3); `weights` and
    # `screen_weights` (S, 3, 3) each vertex as barycentric weights of the source triangle
    # (perspective-correct and screen-space); `front` (S,) whether the source was clockwise
    # on screen; `area` (S,) twice the signed area in fixed units (> 0).
    fixed: NDArray
    screen: NDArray
    depth: NDArray
    inv_w: NDArray
    weights: NDArray
    screen_weights: NDArray
    source: NDArray
    front: NDArray
    area: NDArray

    @property
    def count(self) -> int:
        return len(self.source)


@record(frozen=True)
class QuadBatch:
    # 4 lanes per quad, lanes of a quad consecutive (top-left, top-right, bottom-left, bottom-
    # right): the setup triangle of the lane, pixel column/row, whether the pixel is covered
    # (inside the triangle and the viewport/scissor), and screen-space barycentrics (L, 3)
    # of the setup triangle at the pixel centre (from its exact vertex positions).
    triangle: NDArray
    x: NDArray
    y: NDArray
    covered: NDArray
    barycentric: NDArray

    @property
    def lanes(self) -> int:
        return len(self.x)


def clip_triangles(clip: NDArray, faces: NDArray) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Clip triangles against the view frustum in clip space.

    Args:
        clip: (V, 4) float64 clip-space vertex positions.
        faces: (T, 3) vertex indices.

    Returns:
        positions (S, 3, 4), weights (S, 3, 3) perspective, screen weights (S, 3, 3) and
        source triangle (S,) of the triangles left, in drawing order. A triangle with a
        non-finite vertex is dropped.
    """
    tri = clip[faces]  # (T, 3, 4)
    finite = np.all(np.isfinite(tri), axis=(1, 2))
    dist = tri @ _PLANES.T  # (T, 3, 6)
    inside = np.all(dist >= 0, axis=(1, 2)) & finite
    rejected = np.any(np.all(dist < 0, axis=1), axis=1) | ~finite
    partial = ~inside & ~rejected
    eye = np.broadcast_to(np.eye(3), (len(faces), 3, 3))
    kept = np.flatnonzero(inside)
    pieces = [(tri[kept], eye[kept], eye[kept], kept, np.zeros(len(kept), np.int64))]
    cut = np.flatnonzero(partial)
    if cut.size:
        pieces.append(_clip_polygons(tri[cut], cut))
    positions = np.concatenate([p[0] for p in pieces])
    weights = np.concatenate([p[1] for p in pieces])
    screen = np.concatenate([p[2] for p in pieces])
    source = np.concatenate([p[3] for p in pieces])
    sub = np.concatenate([p[4] for p in pieces])
    order = np.lexsort((sub, source))
    return positions[order], weights[order], screen[order], source[order]


def _clip_polygons(
    tri: NDArray, source: NDArray
) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
    """Sutherland-Hodgman on every triangle at once, then fans of the resulting polygons."""
    count = len(tri)
    pos = np.zeros((count, MAX_POLYGON, 4))
    bar = np.zeros((count, MAX_POLYGON, 3))
    scr = np.zeros((count, MAX_POLYGON, 3))
    pos[:, :3] = tri
    bar[:, :3] = np.eye(3)
    scr[:, :3] = np.eye(3)
    n = np.full(count, 3)
    rows = np.arange(count)
    for plane in _PLANES:
        dist = pos @ plane
        out = [np.zeros_like(pos), np.zeros_like(bar), np.zeros_like(scr)]
        m = np.zeros(count, dtype=np.int64)
        for i in range(MAX_POLYGON):
            valid = i < n
            j = np.where(i + 1 < n, i + 1, 0)
            di, dj = dist[:, i], dist[rows, j]
            keep = valid & (di >= 0)
            _emit(out, m, keep, (pos[:, i], bar[:, i], scr[:, i]))
            m += keep
            crossing = valid & ((di >= 0) != (dj >= 0))
            if crossing.any():
                _emit(out, m, crossing, _intersection(pos, bar, scr, dist, i, j))
                m += crossing
        pos, bar, scr = out
        n = m
    fans = []
    for k in range(1, MAX_POLYGON - 1):
        has = np.flatnonzero(k + 1 < n)
        if has.size:
            corners = np.stack(
                [np.zeros(has.size, np.int64), np.full(has.size, k), np.full(has.size, k + 1)],
                axis=1,
            )
            r = has[:, None]
            fans.append(
                (
                    pos[r, corners],
                    bar[r, corners],
                    scr[r, corners],
                    source[has],
                    np.full(has.size, k),
                )
            )
    if not fans:
        empty = np.zeros((0, 3, 4)), np.zeros((0, 3, 3)), np.zeros((0, 3, 3))
        return (*empty, np.zeros(0, np.int64), np.zeros(0, np.int64))
    return tuple(np.concatenate([f[i] for f in fans]) for i in range(5))  # type: ignore[return-value]


def _emit(out: list[NDArray], cursor: NDArray, where: NDArray, values: tuple[NDArray, ...]) -> None:
    rows = np.flatnonzero(where)
    for target, value in zip(out, values, strict=True):
        target[rows, cursor[rows]] = value[rows]


def _intersection(
    pos: NDArray, bar: NDArray, scr: NDArray, dist: NDArray, i: int, j: NDArray
) -> tuple[NDArray, NDArray, NDArray]:
    """Where each edge i -> j meets the plane, measured from its inside end so that two
    triangles sharing the edge get the same point."""
    rows = np.arange(len(pos))
    di, dj = dist[:, i], dist[rows, j]
    from_i = di >= 0
    a_pos = np.where(from_i[:, None], pos[:, i], pos[rows, j])
    b_pos = np.where(from_i[:, None], pos[rows, j], pos[:, i])
    a_bar = np.where(from_i[:, None], bar[:, i], bar[rows, j])
    b_bar = np.where(from_i[:, None], bar[rows, j], bar[:, i])
    a_scr = np.where(from_i[:, None], scr[:, i], scr[rows, j])
    b_scr = np.where(from_i[:, None], scr[rows, j], scr[:, i])
    da, db = np.where(from_i, di, dj), np.where(from_i, dj, di)
    with np.errstate(all="ignore"):
        t = np.where(da != db, da / (da - db), 0.0)
        wa, wb = a_pos[:, 3], b_pos[:, 3]
        denominator = (1 - t) * wa + t * wb
        s = np.where((wa > 0) & (wb > 0) & (denominator > 0), t * wb / denominator, t)
    point = a_pos + t[:, None] * (b_pos - a_pos)
    return point, a_bar + t[:, None] * (b_bar - a_bar), a_scr + s[:, None] * (b_scr - a_scr)


def setup(
    positions: NDArray,
    weights: NDArray,
    screen_weights: NDArray,
    source: NDArray,
    size: tuple[int, int],
    cull: str | None,
    offset: float = 0.0,
) -> Setup:
    """Perspective divide, viewport (y down), snapping, culling and clockwise ordering.

    Args:
        positions: (S, 3, 4) clipped clip-space positions.
        weights, screen_weights, source: from `clip_triangles`.
        size: (width, height) of the viewport.
        cull: None, 'back' (cull counter-clockwise, D3D's CullMode = CCW) or 'front' (cull
            clockwise).
        offset: moved right and down by this many pixels (0.5: D3D9's pixel centres).
    """
    width, height = size
    w = positions[..., 3]
    with np.errstate(all="ignore"):
        inv_w = 1.0 / w
    ndc = positions[..., :3] * inv_w[..., None]
    sx = (ndc[..., 0] + 1) * 0.5 * width + offset
    sy = (1 - ndc[..., 1]) * 0.5 * height + offset
    fixed = np.stack([np.rint(sx * SUBPIXEL), np.rint(sy * SUBPIXEL)], axis=-1).astype(np.int64)
    area = _area(fixed)
    front = area > 0
    keep = area != 0
    if cull == "back":
        keep &= front
    elif cull == "front":
        keep &= ~front
    flip = area < 0
    order = np.where(flip[:, None], [0, 2, 1], [0, 1, 2])
    rows = np.arange(len(order))[:, None]

    def arrange(a: NDArray) -> NDArray:
        return np.asarray(a[rows, order][keep])

    return Setup(
        fixed=arrange(fixed),
        screen=arrange(np.stack([sx, sy], axis=-1)),
        depth=arrange(ndc[..., 2]),
        inv_w=arrange(inv_w),
        weights=arrange(weights),
        screen_weights=arrange(screen_weights),
        source=source[keep],
        front=front[keep],
        area=np.abs(area)[keep],
    )


def _area(fixed: NDArray) -> NDArray:
    """Twice the signed area; > 0 for a triangle clockwise on screen (y down)."""
    x, y = fixed[..., 0], fixed[..., 1]
    return np.asarray(
        (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    )


def depth_slope(s: Setup) -> NDArray:
    """max(|dz/dx|, |dz/dy|) per triangle in depth units per pixel (for SlopeScaleDepthBias)."""
    x, y = s.fixed[..., 0].astype(np.float64), s.fixed[..., 1].astype(np.float64)
    z = s.depth
    area = s.area.astype(np.float64)
    dzdx = (z[:, 1] - z[:, 0]) * (y[:, 2] - y[:, 0]) - (z[:, 2] - z[:, 0]) * (y[:, 1] - y[:, 0])
    dzdy = (x[:, 1] - x[:, 0]) * (z[:, 2] - z[:, 0]) - (x[:, 2] - x[:, 0]) * (z[:, 1] - z[:, 0])
    return np.asarray(np.maximum(np.abs(dzdx), np.abs(dzdy)) / area * SUBPIXEL)


def quads(
    s: Setup, size: tuple[int, int], scissor: tuple[int, int, int, int] | None = None
) -> Iterator[QuadBatch]:
    """The 2x2 quads of every triangle that cover at least one pixel, in batches of at most
    about BATCH_QUADS quads (a batch never splits a quad)."""
    width, height = size
    x0, y0, x1, y1 = 0, 0, width, height  # the pixels that may be covered: [x0, x1) x [y0, y1)
    if scissor is not None:
        sx, sy, sw, sh = scissor
        x0, y0, x1, y1 = max(sx, 0), max(sy, 0), min(sx + sw, width), min(sy + sh, height)
    if s.count == 0 or x1 <= x0 or y1 <= y0:
        return
    fx, fy = s.fixed[..., 0], s.fixed[..., 1]
    half = SUBPIXEL // 2
    # pixel i is a candidate when its centre (256 i + 128) lies within the bounding box
    px0 = np.maximum(-((half - fx.min(axis=1)) // SUBPIXEL), x0)
    px1 = np.minimum((fx.max(axis=1) - half) // SUBPIXEL, x1 - 1)
    py0 = np.maximum(-((half - fy.min(axis=1)) // SUBPIXEL), y0)
    py1 = np.minimum((fy.max(axis=1) - half) // SUBPIXEL, y1 - 1)
    qx0, qx1, qy0, qy1 = px0 // 2, px1 // 2, py0 // 2, py1 // 2
    rows = np.where((px1 >= px0) & (py1 >= py0), qy1 - qy0 + 1, 0)
    row_tri = np.repeat(np.arange(s.count), rows)
    row_y = qy0[row_tri] + _ramp(rows)
    row_len = (qx1 - qx0 + 1)[row_tri]
    edges = _edges(s)
    bounds = (x0, y0, x1, y1)
    batch = np.cumsum(row_len) // BATCH_QUADS
    starts = np.flatnonzero(np.diff(batch, prepend=-1)) if len(batch) else np.zeros(0, np.int64)
    for start, stop in zip(starts, [*starts[1:], len(batch)], strict=True):
        part = slice(start, stop)
        tri = np.repeat(row_tri[part], row_len[part])
        qy = np.repeat(row_y[part], row_len[part])
        qx = qx0[tri] + _ramp(row_len[part])
        found = _cover(s, edges, tri, qx, qy, bounds)
        if found is not None:
            yield found


def _ramp(counts: NDArray) -> NDArray:
    """0, 1, ..., c-1 for each count c, concatenated."""
    total = int(counts.sum())
    starts = np.repeat(np.cumsum(counts) - counts, counts)
    return np.asarray(np.arange(total) - starts)


def _edges(s: Setup) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Per triangle and edge k (opposite vertex k): E_k(p) = a px + b py + c in fixed units,
    and whether a centre exactly on the edge is inside (top or left edge)."""
    start = s.fixed[:, [1, 2, 0]]
    end = s.fixed[:, [2, 0, 1]]
    dx = end[..., 0] - start[..., 0]
    dy = end[..., 1] - start[..., 1]
    a, b = -dy, dx
    c = dy * start[..., 0] - dx * start[..., 1]
    top_left = (dy < 0) | ((dy == 0) & (dx > 0))
    return a, b, c, top_left


def _cover(
    s: Setup,
    edges: tuple[NDArray, NDArray, NDArray, NDArray],
    tri: NDArray,
    qx: NDArray,
    qy: NDArray,
    bounds: tuple[int, int, int, int],
) -> QuadBatch | None:
    a, b, c, top_left = (e[tri] for e in edges)  # (Q, 3)
    x = (2 * qx[:, None] + _QUAD_X).reshape(-1)
    y = (2 * qy[:, None] + _QUAD_Y).reshape(-1)
    lane_tri = np.repeat(tri, 4)
    px = x * SUBPIXEL + SUBPIXEL // 2
    py = y * SUBPIXEL + SUBPIXEL // 2
    a, b, c, top_left = (np.repeat(e, 4, axis=0) for e in (a, b, c, top_left))
    e = a * px[:, None] + b * py[:, None] + c  # (L, 3) int64
    inside = np.all((e > 0) | ((e == 0) & top_left), axis=1)
    x0, y0, x1, y1 = bounds
    inside &= (x >= x0) & (x < x1) & (y >= y0) & (y < y1)
    any_in_quad = inside.reshape(-1, 4).any(axis=1)
    if not any_in_quad.any():
        return None
    lanes = np.repeat(any_in_quad, 4)
    barycentric = _barycentric(s.screen[lane_tri[lanes]], x[lanes] + 0.5, y[lanes] + 0.5)
    return QuadBatch(lane_tri[lanes], x[lanes], y[lanes], inside[lanes], barycentric)


def _barycentric(corners: NDArray, x: NDArray, y: NDArray) -> NDArray:
    """Screen-space barycentrics (L, 3) of points in triangles `corners` (L, 3, 2), from
    the exact (unsnapped) positions; outside a triangle some are negative (helper lanes)."""
    cx, cy = corners[..., 0], corners[..., 1]
    weights = []
    for k in range(3):
        a, b = (k + 1) % 3, (k + 2) % 3
        weights.append(
            (cx[:, b] - cx[:, a]) * (y - cy[:, a]) - (cy[:, b] - cy[:, a]) * (x - cx[:, a])
        )
    total = weights[0] + weights[1] + weights[2]
    with np.errstate(all="ignore"):
        return np.stack(weights, axis=1) / np.where(total != 0, total, 1.0)[:, None]


def interpolation(s: Setup, batch: QuadBatch) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Per lane: perspective-correct and screen-space weights (L, 3) of the source triangle's
    vertices, the depth z/w, and the clip-space w."""
    lam = batch.barycentric
    tri = batch.triangle
    inv_w = s.inv_w[tri]
    with np.errstate(all="ignore"):
        per_w = lam * inv_w
        total = per_w.sum(axis=1)
        perspective = per_w / total[:, None]
        w = 1.0 / total
    weights = np.einsum("lk,lkj->lj", perspective, s.weights[tri])
    screen = np.einsum("lk,lkj->lj", lam, s.screen_weights[tri])
    depth = np.sum(lam * s.depth[tri], axis=1)
    return weights, screen, depth, w
