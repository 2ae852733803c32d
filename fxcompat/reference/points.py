"""Point lists by D3D9's rules: each point a square of its size in pixels, centred on it.

A point is drawn when its clip-space position lies in D3D's depth range (0 <= z <= w, w > 0);
in x and y it is not clipped, so a square whose centre is off-screen still covers the pixels
of it that are on screen (D3D9 drops only points wholly outside the viewport). The square's
edges are snapped to 1/256 pixel as triangle vertices are (`raster.SUBPIXEL`), and a pixel is
covered when its centre lies inside, or exactly on the left or top edge (the top-left rule, as
for triangles). Fragments come out in 2x2 quads aligned to even pixels, with helper lanes for
derivatives, like `raster.quads`; each lane carries its point and the point-sprite coordinate of
its pixel centre, (0, 0) at the square's top-left and (1, 1) at its bottom-right, which helper
lanes extend past the square, so its derivatives are 1 / size.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from fxcompat.records import record
from fxcompat.reference.raster import BATCH_QUADS, SUBPIXEL, _ramp
from fxcompat.reference.values import NDArray

_QUAD_X = np.array([0, 1, 0, 1])
_QUAD_Y = np.array([0, 0, 1, 1])


@record(frozen=True)
class Points:
    # P points that survive clipping: `source` (P,) the vertex each is; centre (P, 2) in
    # pixels (y down); size (P,) in pixels; depth (P,) z/w; w (P,) clip-space w; fixed
    # (P, 4) the square's left, top, right, bottom edges in 1/256 pixel.
    source: NDArray
    centre: NDArray
    size: NDArray
    depth: NDArray
    w: NDArray
    fixed: NDArray

    @property
    def count(self) -> int:
        return len(self.source)


@record(frozen=True)
class PointBatch:
    # 4 lanes per quad, as raster.QuadBatch: the point of each lane (an index into Points),
    # pixel column and row, whether the pixel is covered, and the sprite coordinate (L, 2).
    point: NDArray
    x: NDArray
    y: NDArray
    covered: NDArray
    sprite: NDArray

    @property
    def lanes(self) -> int:
        return len(self.x)


def setup_points(clip: NDArray, sizes: NDArray, size: tuple[int, int], offset: float) -> Points:
    """The points of a draw in pixels.

    Args:
        clip: (V, 4) float64 clip-space positions.
        sizes: (V,) point sizes in pixels, already clamped (NaN: the point is not drawn).
        size: (width, height) of the viewport.
        offset: moved right and down by this many pixels (0.5: D3D9's pixel centres).
    """
    z, w = clip[:, 2], clip[:, 3]
    with np.errstate(all="ignore"):
        keep = np.isfinite(clip).all(axis=1) & (w > 0) & (z >= 0) & (z <= w)
        keep &= np.isfinite(sizes) & (sizes > 0)
    source = np.flatnonzero(keep)
    clip, sizes = clip[source], sizes[source]
    width, height = size
    ndc = clip[:, :3] / clip[:, 3:]
    centre = np.stack(
        [(ndc[:, 0] + 1) * 0.5 * width + offset, (1 - ndc[:, 1]) * 0.5 * height + offset], axis=1
    )
    half = sizes[:, None] / 2
    fixed = np.rint(np.concatenate([centre - half, centre + half], axis=1) * SUBPIXEL)
    return Points(source, centre, sizes, ndc[:, 2], clip[:, 3], fixed.astype(np.int64))


def point_quads(
    points: Points, size: tuple[int, int], scissor: tuple[int, int, int, int] | None = None
) -> Iterator[PointBatch]:
    """The 2x2 quads of every point that cover at least one pixel of the viewport (or the
    scissor rectangle), in batches of at most about BATCH_QUADS quads."""
    width, height = size
    x0, y0, x1, y1 = 0, 0, width, height
    if scissor is not None:
        sx, sy, sw, sh = scissor
        x0, y0, x1, y1 = max(sx, 0), max(sy, 0), min(sx + sw, width), min(sy + sh, height)
    if points.count == 0 or x1 <= x0 or y1 <= y0:
        return
    left, top, right, bottom = points.fixed.T
    half = SUBPIXEL // 2
    # pixel i is covered when left <= 256 i + 128 < right (and so for rows)
    px0 = np.maximum(-((half - left) // SUBPIXEL), x0)
    px1 = np.minimum(-((half - right) // SUBPIXEL) - 1, x1 - 1)
    py0 = np.maximum(-((half - top) // SUBPIXEL), y0)
    py1 = np.minimum(-((half - bottom) // SUBPIXEL) - 1, y1 - 1)
    rows = np.where((px1 >= px0) & (py1 >= py0), py1 // 2 - py0 // 2 + 1, 0)
    row_point = np.repeat(np.arange(points.count), rows)
    row_y = (py0 // 2)[row_point] + _ramp(rows)
    row_len = (px1 // 2 - px0 // 2 + 1)[row_point]
    batch = np.cumsum(row_len) // BATCH_QUADS
    starts = np.flatnonzero(np.diff(batch, prepend=-1)) if len(batch) else np.zeros(0, np.int64)
    bounds = (x0, y0, x1, y1)
    for start, stop in zip(starts, [*starts[1:], len(batch)], strict=True):
        part = slice(start, stop)
        point = np.repeat(row_point[part], row_len[part])
        qy = np.repeat(row_y[part], row_len[part])
        qx = (px0 // 2)[point] + _ramp(row_len[part])
        yield _lanes(points, point, qx, qy, bounds)


def _lanes(
    points: Points, point: NDArray, qx: NDArray, qy: NDArray, bounds: tuple[int, int, int, int]
) -> PointBatch:
    x = (2 * qx[:, None] + _QUAD_X).reshape(-1)
    y = (2 * qy[:, None] + _QUAD_Y).reshape(-1)
    lane_point = np.repeat(point, 4)
    left, top, right, bottom = points.fixed[lane_point].T
    px, py = x * SUBPIXEL + SUBPIXEL // 2, y * SUBPIXEL + SUBPIXEL // 2
    x0, y0, x1, y1 = bounds
    covered = (px >= left) & (px < right) & (py >= top) & (py < bottom)
    covered &= (x >= x0) & (x < x1) & (y >= y0) & (y < y1)
    centre, size = points.centre[lane_point], points.size[lane_point]
    sprite = 0.5 + (np.stack([x, y], axis=1) + 0.5 - centre) / size[:, None]
    return PointBatch(lane_point, x, y, covered, sprite)
