"""HLSL's `noise(x)`: gradient noise in one to four dimensions, for texture shaders.

fxc allows `noise` only in tx_1_0 texture shaders, the functions D3DX fills a texture with
(`D3DXFillTextureTX`); the preview rig evaluates those with the reference evaluator. D3DX
computes Ken Perlin's gradient noise, and so does this: at each corner of the unit lattice cell
around x a pseudo-random gradient, the dot products of the gradients with x's offsets from the
corners blended by Perlin's quintic fade 6t^5 - 15t^4 + 10t^3 along each axis. A corner's
gradient is picked by its hash (a chain of lookups in a fixed permutation of 0..255 made here)
from a set of evenly spread directions: 16 slopes in [-1, 1] in 1D, the 8 compass directions in
2D, and, as Perlin's improved noise, the 12 cube-edge directions in 3D and the 32 with one zero
component in 4D; so the noise is 0 at every lattice point, smooth, repeats every 256 units and
lies in [-1, 1], as D3DX's does. Its values are not D3DX's, whose permutation is its own.
"""

from __future__ import annotations

import itertools

import numpy as np

from fxcompat.reference.values import NDArray


def _permutation(seed: int = 0x5EED) -> NDArray:
    """0..255 shuffled by Fisher-Yates driven by a 32-bit LCG: the same on every machine."""
    table = list(range(256))
    state = seed
    for i in range(255, 0, -1):
        state = (1664525 * state + 1013904223) % 2**32
        j = state % (i + 1)
        table[i], table[j] = table[j], table[i]
    return np.array(table, dtype=np.int64)


PERMUTATION = _permutation()


def _gradients(dims: int) -> NDArray:
    """The gradient directions of `dims`-dimensional noise, scaled so the noise's bound,
    |g| sqrt(n) / 2, is 1."""
    if dims == 1:
        return np.asarray(np.linspace(-1.0, 1.0, 16)[:, None] * 2.0)
    if dims == 2:
        angles = np.arange(8) * np.pi / 4
        return np.asarray(np.stack([np.cos(angles), np.sin(angles)], axis=1) * np.sqrt(2.0))
    edges = [g for g in itertools.product((-1.0, 0.0, 1.0), repeat=dims) if g.count(0.0) == 1]
    return np.asarray(np.array(edges) * (2.0 / np.sqrt((dims - 1) * dims)))


GRADIENTS = {dims: _gradients(dims) for dims in (1, 2, 3, 4)}


def noise(x: NDArray) -> NDArray:
    """Gradient noise of (lanes,) or (lanes, n) points, n <= 4: (lanes,) float64 in [-1, 1];
    NaN where a coordinate is NaN or infinite."""
    points = np.asarray(x, dtype=np.float64)
    points = points.reshape(len(points), -1) if points.ndim else points.reshape(1, 1)
    finite: NDArray = np.asarray(np.isfinite(points).all(axis=1))
    points = np.where(finite[:, None], points, 0.0)
    base = np.floor(points)
    cell = base.astype(np.int64)
    offset = points - base
    fade = offset**3 * (offset * (offset * 6 - 15) + 10)
    dims = points.shape[1]
    total = np.zeros(len(points))
    for corner in itertools.product((0, 1), repeat=dims):
        step = np.array(corner)
        table = GRADIENTS[dims]
        gradient = table[_hash(cell + step) % len(table)]
        weight = np.prod(np.where(step == 1, fade, 1 - fade), axis=1)
        total += weight * np.sum(gradient * (offset - step), axis=1)
    return np.where(finite, total, np.nan)


def _hash(cell: NDArray) -> NDArray:
    hashed = np.zeros(len(cell), dtype=np.int64)
    for axis in range(cell.shape[1]):
        hashed = PERMUTATION[(hashed + cell[:, axis]) & 255]
    return hashed
