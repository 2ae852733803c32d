"""Texture sampling by the D3D9/GL rules, on lane arrays: mip level of detail, filters,
address modes and border colour, for 1D, 2D, 3D and cube textures.

A `TextureUnit` is one texture (a `TextureData` mip chain, row 0 the top row, read as unorm8)
with one sampler's resolved states (`runtime.states.resolve_sampler`: XNA's defaults where a
field is unset). `read()` takes coordinates per lane and either an explicit lod
(`tex2Dlod`, `SampleLevel`) or the coordinates' screen-space gradients (from the evaluator's
2x2 quads for the implicit forms, or given by `tex2Dgrad` / `SampleGrad`), plus an optional
shader bias (`tex2Dbias`, `SampleBias`).

The level of detail is GL's (which is D3D's): rho = the larger of the two gradient lengths in
level-0 texels, lambda = log2(rho) + sampler bias + shader bias, clamped to [MinLOD (D3D9's
MaxMipLevel), MaxLOD]; lambda <= c magnifies (c = 0.5 for a linear magnification with a point
mip filter, else 0). MipFilter Point takes the nearest level, Linear blends the two around
lambda, None reads level 0. Point and linear filters address texel indices: Wrap, Mirror,
Clamp, Border (texels outside read the border colour) and MirrorOnce. A 1D texture is a 2D
texture one texel high read at v = 0.5, as on the GLSL path. Cube maps pick the face by the
major axis (ties to x, then y) and filter seamlessly: a tap past a face's edge reads the
neighbouring face, a tap past a corner the mean of the three texels there (D3D10's rule, and
llvmpipe's). Anisotropic filtering is read as trilinear; comparison and min/max filter
reductions are not evaluated.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fxcompat.content import TextureData
from fxcompat.records import record
from fxcompat.reference.values import NDArray, unsupported
from fxcompat.runtime.states import (
    GL_CLAMP_TO_BORDER,
    GL_CLAMP_TO_EDGE,
    GL_LINEAR,
    GL_LINEAR_MIPMAP_LINEAR,
    GL_LINEAR_MIPMAP_NEAREST,
    GL_MIRROR_CLAMP_TO_EDGE,
    GL_MIRRORED_REPEAT,
    GL_NEAREST,
    GL_NEAREST_MIPMAP_LINEAR,
    GL_NEAREST_MIPMAP_NEAREST,
    GL_REPEAT,
    SamplerSettings,
)

# min filter (GL enum) -> (filter within a level, mip filter)
_MIN_FILTERS = {
    GL_NEAREST: ("point", "none"),
    GL_LINEAR: ("linear", "none"),
    GL_NEAREST_MIPMAP_NEAREST: ("point", "point"),
    GL_LINEAR_MIPMAP_NEAREST: ("linear", "point"),
    GL_NEAREST_MIPMAP_LINEAR: ("point", "linear"),
    GL_LINEAR_MIPMAP_LINEAR: ("linear", "linear"),
}
_ADDRESS = {
    GL_REPEAT: "wrap",
    GL_MIRRORED_REPEAT: "mirror",
    GL_CLAMP_TO_EDGE: "clamp",
    GL_CLAMP_TO_BORDER: "border",
    GL_MIRROR_CLAMP_TO_EDGE: "mirroronce",
}
# Cube faces (+X -X +Y -Y +Z -Z): major axis, and the signed axes giving sc and tc.
_CUBE_AXES = (
    (0, (-1, 2), (-1, 1)),
    (0, (1, 2), (-1, 1)),
    (1, (1, 0), (1, 2)),
    (1, (1, 0), (-1, 2)),
    (2, (1, 0), (-1, 1)),
    (2, (-1, 0), (-1, 1)),
)


@record(frozen=True)
class TextureUnit:
    # levels: the mip chain as floats in [0, 1] (layout as TextureData's); dimension: how the
    # sampler reads it ('1D', '2D', '3D', 'CUBE'); settings: the sampler's resolved states.
    levels: tuple[NDArray, ...]
    dimension: str
    settings: SamplerSettings

    @classmethod
    def make(
        cls, data: TextureData, dimension: str, settings: SamplerSettings, float_dtype: Any
    ) -> TextureUnit:
        levels = tuple(np.asarray(level, dtype=float_dtype) / 255 for level in data.levels)
        return cls(levels, dimension, settings)

    def read(
        self,
        coords: NDArray,
        *,
        lod: NDArray | None = None,
        bias: NDArray | None = None,
        gradients: tuple[NDArray, NDArray] | None = None,
    ) -> NDArray:
        """RGBA (n, 4) at `coords` (n, k); lod, bias (n,) and gradients (n, k) per lane."""
        lanes = max([coords.shape[0]] + [np.shape(a)[0] for a in (lod, bias) if a is not None])
        coords = np.broadcast_to(coords, (lanes, coords.shape[1]))
        face = None
        if self.dimension == "CUBE":
            face, coords, gradients = _cube_coordinates(coords, gradients, self._size(0)[0])
        elif self.dimension == "1D":
            coords, gradients = _as_2d(coords, gradients)
        lam = self._lambda(lanes, lod, bias, gradients)
        return self._filtered(coords, face, lam)

    # ---- level of detail

    def _size(self, level: int) -> tuple[int, ...]:
        """Texels per coordinate axis (u, v[, w]) of a level."""
        shape = self.levels[level].shape[:-1]
        if self.dimension == "CUBE":
            return (shape[2], shape[1])
        return tuple(reversed(shape))

    def _lambda(
        self,
        lanes: int,
        lod: NDArray | None,
        bias: NDArray | None,
        gradients: tuple[NDArray, NDArray] | None,
    ) -> NDArray:
        settings = self.settings
        if lod is not None:
            lam = np.broadcast_to(np.asarray(lod, dtype=np.float64), (lanes,))
        elif gradients is not None:
            size = np.array(self._size(0), dtype=np.float64)
            dx, dy = (np.asarray(g, dtype=np.float64)[:, : len(size)] * size for g in gradients)
            rho = np.maximum(np.sqrt(np.sum(dx * dx, axis=1)), np.sqrt(np.sum(dy * dy, axis=1)))
            lam = np.log2(np.broadcast_to(rho, (lanes,)))
        else:
            lam = np.zeros(lanes)
        lam = lam + settings.lod_bias
        if bias is not None:
            lam = lam + np.asarray(bias, dtype=np.float64)
        return np.asarray(np.clip(np.nan_to_num(lam, nan=0.0), settings.min_lod, settings.max_lod))

    # ---- filtering

    def _filtered(self, coords: NDArray, face: NDArray | None, lam: NDArray) -> NDArray:
        settings = self.settings
        if settings.min_filter not in _MIN_FILTERS:
            raise unsupported(f"the sampler min filter {settings.min_filter:#x}")
        min_filter, mip = _MIN_FILTERS[settings.min_filter]
        mag_filter = "linear" if settings.mag_filter == GL_LINEAR else "point"
        c = (
            0.5
            if mag_filter == "linear"
            and settings.min_filter in (GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR)
            else 0.0
        )
        last = len(self.levels) - 1
        magnify = lam <= c
        first = np.zeros(len(lam), dtype=np.int64)
        second = np.zeros(len(lam), dtype=np.int64)
        weight = np.zeros(len(lam))
        if mip == "point":
            nearest = np.where(lam <= 0.5, 0, np.ceil(lam + 0.5) - 1)
            first = np.clip(nearest, 0, last).astype(np.int64)
        elif mip == "linear":
            low = np.floor(np.clip(lam, 0, last))
            first = low.astype(np.int64)
            second = np.minimum(first + 1, last)
            weight = np.where(lam >= last, 0.0, lam - low)
        first = np.where(magnify, 0, first)
        weight = np.where(magnify, 0.0, weight)
        out = np.zeros((len(lam), 4), dtype=self.levels[0].dtype)
        for level in range(last + 1):
            for use_mag in (True, False):
                filt = mag_filter if use_mag else min_filter
                share = np.where(first == level, 1 - weight, 0) + np.where(
                    (second == level) & (weight > 0), weight, 0
                )
                lanes = np.flatnonzero((share > 0) & (magnify == use_mag))
                if lanes.size:
                    texels = self._level_read(
                        level, filt, coords[lanes], None if face is None else face[lanes]
                    )
                    out[lanes] += share[lanes, None].astype(out.dtype) * texels
        return out

    def _level_read(self, level: int, filt: str, coords: NDArray, face: NDArray | None) -> NDArray:
        data = self.levels[level]
        if self.dimension == "CUBE":
            assert face is not None
            data2d = data  # (6, s, s, 4), indexed with the face first
            return _filter(data2d, coords, filt, self._modes(2), self._border(), face)
        if self.dimension == "3D":
            return _filter(data, coords, filt, self._modes(3), self._border(), None)
        return _filter(data, coords, filt, self._modes(2), self._border(), None)

    def _modes(self, axes: int) -> tuple[str, ...]:
        return tuple(_ADDRESS[mode] for mode in self.settings.address[:axes])

    def _border(self) -> NDArray:
        border = self.settings.border or (0.0, 0.0, 0.0, 0.0)
        return np.asarray(border, dtype=self.levels[0].dtype)


def _as_2d(
    coords: NDArray, gradients: tuple[NDArray, NDArray] | None
) -> tuple[NDArray, tuple[NDArray, NDArray] | None]:
    """A 1D read as a 2D read of a one-texel-high texture at v = 0.5 (no v gradient)."""
    u = coords[:, :1]
    flat = np.concatenate([u, np.full_like(u, 0.5)], axis=1)
    if gradients is None:
        return flat, None
    dx, dy = (np.concatenate([g[:, :1], np.zeros_like(g[:, :1])], axis=1) for g in gradients)
    return flat, (dx, dy)


def _cube_coordinates(
    direction: NDArray, gradients: tuple[NDArray, NDArray] | None, size: int
) -> tuple[NDArray, NDArray, tuple[NDArray, NDArray] | None]:
    """(face, (s, t) per lane, gradients of s and t on that face) for cube directions."""
    d = np.asarray(direction, dtype=np.float64)
    major = np.argmax(np.abs(d), axis=1)
    lanes = np.arange(len(d))
    negative = d[lanes, major] < 0
    face = major * 2 + negative
    ma = np.zeros(len(d))
    sc, tc = np.zeros(len(d)), np.zeros(len(d))
    for index, (axis, (s_sign, s_axis), (t_sign, t_axis)) in enumerate(_CUBE_AXES):
        chosen = face == index
        ma[chosen] = np.abs(d[chosen, axis])
        sc[chosen] = s_sign * d[chosen, s_axis]
        tc[chosen] = t_sign * d[chosen, t_axis]
    safe = np.where(ma > 0, ma, 1.0)
    st = np.stack([(sc / safe + 1) / 2, (tc / safe + 1) / 2], axis=1)
    if gradients is None:
        return face, st, None
    derived = []
    for g in gradients:
        g = np.broadcast_to(np.asarray(g, dtype=np.float64), d.shape)
        dma, dsc, dtc = np.zeros(len(d)), np.zeros(len(d)), np.zeros(len(d))
        for index, (axis, (s_sign, s_axis), (t_sign, t_axis)) in enumerate(_CUBE_AXES):
            chosen = face == index
            dma[chosen] = np.sign(d[chosen, axis]) * g[chosen, axis]
            dsc[chosen] = s_sign * g[chosen, s_axis]
            dtc[chosen] = t_sign * g[chosen, t_axis]
        # d(sc/|ma|)/2 = (dsc |ma| - sc d|ma|) / (2 ma^2)
        ds = (dsc * ma - sc * dma) / (2 * safe * safe)
        dt = (dtc * ma - tc * dma) / (2 * safe * safe)
        derived.append(np.stack([ds, dt], axis=1))
    return face, st, (derived[0], derived[1])


def address(index: NDArray, size: int, mode: str) -> tuple[NDArray, NDArray]:
    """A texel index through an address mode: (the index read, whether it is inside; outside
    a Border texture the border colour is read)."""
    if mode == "wrap":
        return index % size, np.ones(index.shape, dtype=bool)
    if mode == "mirror":
        tile = index % (2 * size)
        return np.where(tile < size, tile, 2 * size - 1 - tile), np.ones(index.shape, dtype=bool)
    if mode == "mirroronce":
        mirrored = np.where(index >= 0, index, -1 - index)
        return np.clip(mirrored, 0, size - 1), np.ones(index.shape, dtype=bool)
    inside = (index >= 0) & (index < size)
    if mode == "border":
        return np.clip(index, 0, size - 1), inside
    return np.clip(index, 0, size - 1), np.ones(index.shape, dtype=bool)


def _filter(
    data: NDArray,
    coords: NDArray,
    filt: str,
    modes: tuple[str, ...],
    border: NDArray,
    face: NDArray | None,
) -> NDArray:
    """Point or linear filtering of one level: `data` (..., 4) with spatial axes reversed from
    the coordinates (u is the last spatial axis); `face` picks a cube face first (whose taps
    past an edge read the neighbouring face: seamless, as D3D10 filters cube maps)."""
    spatial = data.shape[1:-1] if face is not None else data.shape[:-1]
    axes = len(spatial)
    sizes = spatial[::-1]  # texels along u, v[, w]
    coords = np.asarray(coords, dtype=np.float64)[:, :axes]
    taps: list[list[tuple[NDArray, NDArray]]] = []  # per axis: (raw texel index, weight)
    for axis in range(axes):
        scaled = coords[:, axis] * sizes[axis]
        if filt == "point":
            index = np.floor(scaled).astype(np.int64)
            if face is not None:
                index = np.clip(index, 0, sizes[axis] - 1)
            taps.append([(index, np.ones(len(scaled)))])
            continue
        x = scaled - 0.5
        x0 = np.floor(x)
        frac = x - x0
        taps.append([(x0.astype(np.int64), 1 - frac), (x0.astype(np.int64) + 1, frac)])
    out = np.zeros((len(coords), 4), dtype=data.dtype)
    for combo in np.ndindex(*(len(t) for t in taps)):
        chosen = [taps[axis][k] for axis, k in enumerate(combo)]
        weight = np.prod([w for _, w in chosen], axis=0)
        if face is not None:
            texels = _cube_texels(data, face, chosen[0][0], chosen[1][0])
        else:
            texels = _texels(data, [i for i, _ in chosen], sizes, modes, border)
        out += weight[:, None].astype(data.dtype) * texels
    return out


def _texels(
    data: NDArray,
    index: list[NDArray],
    sizes: tuple[int, ...],
    modes: tuple[str, ...],
    border: NDArray,
) -> NDArray:
    """Texels at raw indices (u, v[, w]) through the address modes; Border outside."""
    read, inside = [], np.ones(len(index[0]), dtype=bool)
    for axis, raw in enumerate(index):
        addressed, within = address(raw, sizes[axis], modes[axis])
        read.append(addressed)
        inside &= within
    texels = data[tuple(reversed(read))]  # row-major: the last axis is u
    return np.asarray(np.where(inside[:, None], texels, border))


def _cube_texels(data: NDArray, face: NDArray, i: NDArray, j: NDArray) -> NDArray:
    """Texels of cube `face` at (i, j), a tap past an edge read from the face across it; past
    a corner, the mean of the three texels around the corner."""
    size = data.shape[1]
    out_i, out_j = (i < 0) | (i >= size), (j < 0) | (j >= size)
    result = _cube_fetch(data, face, i, j)
    corner = out_i & out_j
    if corner.any():
        ci, cj = np.clip(i, 0, size - 1), np.clip(j, 0, size - 1)
        mean = (
            _cube_fetch(data, face, ci, cj)
            + _cube_fetch(data, face, i, cj)
            + _cube_fetch(data, face, ci, j)
        ) / 3
        result = np.where(corner[:, None], mean, result)
    return result


def _cube_fetch(data: NDArray, face: NDArray, i: NDArray, j: NDArray) -> NDArray:
    """The texel whose centre lies in the direction of texel (i, j) of `face` (indices may lie
    one past an edge: the direction then falls on the neighbouring face)."""
    size = data.shape[1]
    inside = (i >= 0) & (i < size) & (j >= 0) & (j < size)
    fetched = np.zeros((len(i), 4), dtype=data.dtype)
    if inside.any():
        fetched[inside] = data[face[inside], j[inside], i[inside]]
    outside = np.flatnonzero(~inside)
    if outside.size == 0:
        return fetched
    sc = 2 * (i[outside] + 0.5) / size - 1
    tc = 2 * (j[outside] + 0.5) / size - 1
    direction = np.zeros((outside.size, 3))
    for index, (axis, (s_sign, s_axis), (t_sign, t_axis)) in enumerate(_CUBE_AXES):
        chosen = face[outside] == index
        direction[chosen, axis] = 1.0 if index % 2 == 0 else -1.0
        direction[chosen, s_axis] = s_sign * sc[chosen]
        direction[chosen, t_axis] = t_sign * tc[chosen]
    new_face, st, _ = _cube_coordinates(direction, None, size)
    ni = np.clip(np.floor(st[:, 0] * size).astype(np.int64), 0, size - 1)
    nj = np.clip(np.floor(st[:, 1] * size).astype(np.int64), 0, size - 1)
    fetched[outside] = data[new_face, nj, ni]
    return fetched
