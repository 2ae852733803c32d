"""Numpy sampling of textures by D3D9's rules, and the effect text and inputs that the texture
tests share: texel-centre coordinates, gradients of a known footprint, random mip chains.

The reference is written from D3D9's definitions (address modes on texel indices, cube faces
by the major axis, point and bilinear filters, a linear or nearest blend of mip levels), not
from the GLSL fxcompat emits.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fxcompat.content import TextureData, make_texture

F = np.float64
Array = Any

# llvmpipe blends two mip levels with an 8-bit weight (Mesa's lerp of unorm8 texels): the
# result is within 1/255 of the exact blend. Fetches of one level are exact n/255 values,
# within float32 rounding (TEXEL).
BLEND = 1.0 / 255 + 1e-6
TEXEL = 1e-6

SIZES = {"1D": (1, 16), "2D": (8, 8), "3D": (8, 8, 8), "CUBE": (6, 8, 8)}
COORDS = {"1D": 1, "2D": 2, "3D": 3, "CUBE": 3}
FLOAT_TYPE = {1: "float", 2: "float2", 3: "float3"}
PIXEL_ONLY = ("pixel",)

SAMPLER = """
texture{dim} Tex;
sampler{dim} S = sampler_state
{{
    Texture = <Tex>;
    MinFilter = Point;
    MagFilter = Point;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
    AddressW = Wrap;
}};
"""
# The same sampler in D3D10 syntax, for the texture methods.
SAMPLER_STATE = """
Texture{dim} Tex;
SamplerState S
{{
    Filter = MIN_MAG_POINT_MIP_LINEAR;
    AddressU = WRAP;
    AddressV = WRAP;
    AddressW = WRAP;
}};
"""
D3D10_NAMES = {"1D": "1D", "2D": "2D", "3D": "3D", "CUBE": "Cube"}


def declarations(dim: str, hlsl: str) -> str:
    """The texture and sampler `hlsl` reads: D3D9 style, or D3D10 for a `Tex.Sample...`."""
    if "Tex." in hlsl:
        return SAMPLER_STATE.format(dim=D3D10_NAMES[dim])
    return SAMPLER.format(dim=dim)


def random_texture(dimension: str, seed: int) -> TextureData:
    rng = np.random.default_rng(seed)
    texels = rng.integers(0, 256, (*SIZES[dimension], 4), dtype=np.uint8)
    return make_texture(texels, dimension, name=f"random {dimension}")


# ---- numpy: D3D9 sampling of a mip chain --------------------------------------------------

# Cube face selection (D3D9's, which GL shares): for each face, the major axis and the signed
# axes giving s and t, with s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.
_CUBE_AXES = (
    (0, (-1, 2), (-1, 1)),  # +X: sc = -rz, tc = -ry
    (0, (1, 2), (-1, 1)),  # -X: sc = +rz, tc = -ry
    (1, (1, 0), (1, 2)),  # +Y: sc = +rx, tc = +rz
    (1, (1, 0), (-1, 2)),  # -Y: sc = +rx, tc = -rz
    (2, (1, 0), (-1, 1)),  # +Z: sc = +rx, tc = -ry
    (2, (-1, 0), (-1, 1)),  # -Z: sc = -rx, tc = -ry
)


def cube_face(direction: Array) -> tuple[Array, Array, Array]:
    """(face index, s, t) of each direction (n, 3)."""
    major = np.argmax(np.abs(direction), axis=1)
    negative = direction[np.arange(len(direction)), major] < 0
    face = major * 2 + negative
    s, t = np.zeros(len(direction)), np.zeros(len(direction))
    for index, (axis, (s_sign, s_axis), (t_sign, t_axis)) in enumerate(_CUBE_AXES):
        chosen = face == index
        ma = np.abs(direction[chosen, axis])
        s[chosen] = (s_sign * direction[chosen, s_axis] / ma + 1) / 2
        t[chosen] = (t_sign * direction[chosen, t_axis] / ma + 1) / 2
    return face, s, t


def address(index: Array, size: int, mode: str) -> tuple[Array, Array]:
    """D3D9's texture address modes on texel indices: (the index read, whether it is inside;
    outside is the border colour)."""
    if mode == "wrap":
        return index % size, np.ones(len(index), bool)
    if mode == "mirror":  # every other tile reversed
        tile = index % (2 * size)
        return np.where(tile < size, tile, 2 * size - 1 - tile), np.ones(len(index), bool)
    if mode == "mirroronce":  # reversed once about 0, then clamped
        return np.clip(np.where(index >= 0, index, -1 - index), 0, size - 1), np.ones(
            len(index), bool
        )
    inside = (index >= 0) & (index < size)
    return np.clip(index, 0, size - 1), (inside if mode == "border" else np.ones(len(index), bool))


def point_sample(
    level: Array, dimension: str, coords: Array, modes: str = "wrap", border: Array | None = None
) -> Array:
    """The texel of `level` each coordinate row falls in, as 0..1 floats; `modes` is one
    address mode for every axis, `border` the colour outside (0..1 RGBA)."""
    if dimension == "CUBE":
        face, s, t = cube_face(coords)
        size = level.shape[1]
        i = np.clip(np.floor(s * size).astype(int), 0, size - 1)
        j = np.clip(np.floor(t * size).astype(int), 0, size - 1)
        return level[face, j, i] / 255.0
    # coords are (u, v, w); the level's axes are (..., h, w) reversed.
    spatial = level.shape[:-1][::-1] if dimension != "1D" else level.shape[1:2]
    index, inside = [], np.ones(len(coords), bool)
    for axis, n in enumerate(spatial):
        read, within = address(np.floor(coords[:, axis] * n).astype(int), n, modes)
        index.append(read)
        inside &= within
    texels = level[0, index[0]] if dimension == "1D" else level[tuple(index[::-1])]
    result = texels / 255.0
    if border is not None:
        result[~inside] = border
    return result


def sample(texture: TextureData, coords: Array, lod: Array) -> Array:
    """Point min/mag, linear mip: levels floor(lod) and the next, blended by the fraction
    (lod clamped to the chain; at or below 0 it is level 0, magnified)."""
    return filtered_sample(texture, coords, lod, "point", "linear")


def bilinear_sample(
    level: Array, coords: Array, mode: str = "wrap", border: Array | None = None
) -> Array:
    """D3D9's linear filter on a 2D level (h, w, 4): the four texels around u * w - 0.5,
    v * h - 0.5, each addressed by `mode` (outside a Border texture: `border`), weighted by
    the fractions."""
    height, width = level.shape[:2]
    x, y = coords[:, 0] * width - 0.5, coords[:, 1] * height - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    result = np.zeros((len(coords), 4))
    for dx, wx in ((0, 1 - fx), (1, fx)):
        for dy, wy in ((0, 1 - fy), (1, fy)):
            i, inside_i = address(x0 + dx, width, mode)
            j, inside_j = address(y0 + dy, height, mode)
            texels = level[j, i] / 255.0
            if border is not None:
                texels[~(inside_i & inside_j)] = border
            result += wx * wy * texels
    return result


def filtered_sample(
    texture: TextureData,
    coords: Array,
    lod: Array,
    filter: str,
    mip: str,
    mode: str = "wrap",
    border: Array | None = None,
) -> Array:
    """A read with min = mag = `filter` ("point", or "linear" for 2D) and MipFilter `mip`
    ("none": level 0; "point": the nearest level; "linear": the two nearest blended)."""
    last = len(texture.levels) - 1
    lod = np.clip(np.broadcast_to(np.asarray(lod, dtype=F), (len(coords),)), 0.0, last)

    def level_read(level: int) -> Array:
        data = texture.levels[level]
        if filter == "linear":
            assert texture.dimension == "2D"
            return bilinear_sample(data, coords, mode, border)
        return point_sample(data, texture.dimension, coords, mode, border)

    if mip == "none":
        return level_read(0)
    if mip == "point":
        nearest = np.floor(lod + 0.5).astype(int)
        result = np.zeros((len(coords), 4))
        for level in np.unique(nearest):
            result[nearest == level] = level_read(int(level))[nearest == level]
        return result
    low = np.floor(lod).astype(int)
    weight = lod - low
    result = np.zeros((len(coords), 4))
    for level in range(last + 1):
        share = np.where(low == level, 1 - weight, 0) + np.where(low + 1 == level, weight, 0)
        if np.any(share > 0):
            result += share[:, None] * level_read(level)
    return result


def texel_centres(dimension: str, rng: np.random.Generator, count: int) -> Array:
    """(count, 3) coordinates at level-0 texel centres (zero-padded), some a wrap away; cube:
    directions of random length through face texel centres."""
    if dimension == "CUBE":
        size = SIZES["CUBE"][1]
        face = rng.integers(0, 6, count)
        s, t = ((rng.integers(0, size, count) + 0.5) / size for _ in range(2))
        ma = rng.uniform(0.5, 2.0, count)
        direction = np.zeros((count, 3))
        for index, (axis, (s_sign, s_axis), (t_sign, t_axis)) in enumerate(_CUBE_AXES):
            chosen = face == index
            direction[chosen, axis] = ma[chosen] * (1 if index % 2 == 0 else -1)
            direction[chosen, s_axis] = s_sign * (2 * s[chosen] - 1) * ma[chosen]
            direction[chosen, t_axis] = t_sign * (2 * t[chosen] - 1) * ma[chosen]
        return direction
    spatial = SIZES[dimension][::-1][1:] if dimension != "1D" else (SIZES["1D"][1],)
    coords = np.zeros((count, 3))
    for axis, n in enumerate(spatial):
        coords[:, axis] = (rng.integers(0, n, count) + 0.5) / n + rng.integers(-1, 2, count)
    return coords


def gradients(dimension: str, coords: Array, lod: Array) -> tuple[Array, Array]:
    """ddx, ddy (count, 3) along the texture's first two axes whose footprint is 2^lod texels
    of level 0 (for a cube, along the face's s and t axes, scaled by the major axis)."""
    count = len(coords)
    ddx, ddy = np.zeros((count, 3)), np.zeros((count, 3))
    if dimension == "CUBE":
        face, _, _ = cube_face(coords)
        size = SIZES["CUBE"][1]
        ma = np.abs(coords[np.arange(count), face // 2])
        step = 2.0**lod * 2 * ma / size  # ds = d(sc) / (2 |ma|), in texels: * size
        for index, (_, (_, s_axis), (_, t_axis)) in enumerate(_CUBE_AXES):
            chosen = face == index
            ddx[chosen, s_axis] = step[chosen]
            ddy[chosen, t_axis] = step[chosen]
        return ddx, ddy
    width = SIZES[dimension][-1]
    ddx[:, 0] = 2.0**lod / width
    if dimension != "1D":
        ddy[:, 1] = 2.0**lod / SIZES[dimension][-2]
    return ddx, ddy


def float4(xyz: Array, w: Array) -> Any:
    return np.column_stack([xyz, w]).astype(np.float32)
