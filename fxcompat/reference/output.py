"""The output merger: depth and stencil tests, blending and colour write masks, in draw order.

A `Framebuffer` holds colour (RGBA, float, or 8-bit values as an RGBA8 target stores them),
a [0, 1] depth buffer held as 24-bit unorm values (a fragment's depth is rounded to it before
the test, as D24S8 targets do) cleared to 1, and an 8-bit stencil buffer cleared to 0. `merge` takes
one pass's surviving fragments (pixel, draw-order key, depth, colour, facing) and applies them
as a GPU would, one after another per pixel: fragments are sorted by pixel and draw order and
applied in layers, the k-th fragment of every pixel at once, so the loop runs over depth
complexity, never over pixels. The states are the pass's `runtime.states.PassStates` (GL
enums and operators after XNA's defaults), read as D3D defines them: stencil test, then depth
test (no depth write when the test is off), then the blend equation with every factor and op,
then the channel mask. An RGBA8 target clamps the shader's colour and the blend factor to
[0, 1] and rounds each write to 8 bits; a float target keeps values as they are (RGBA32F).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from fxcompat.records import record
from fxcompat.reference.values import NDArray
from fxcompat.runtime.states import (
    GL_ALWAYS,
    GL_EQUAL,
    GL_GEQUAL,
    GL_GREATER,
    GL_LEQUAL,
    GL_LESS,
    GL_NEVER,
    GL_NOTEQUAL,
    PassStates,
    StencilSide,
)

_DEPTH_TESTS: dict[str, Callable[[NDArray, NDArray], NDArray]] = {
    "<": np.less,
    "<=": np.less_equal,
    "==": np.equal,
    ">": np.greater,
    ">=": np.greater_equal,
    "!=": np.not_equal,
    "0": lambda a, b: np.zeros(np.shape(a), dtype=bool),
    "1": lambda a, b: np.ones(np.shape(a), dtype=bool),
}
_COMPARE: dict[int, Callable[[NDArray, NDArray], NDArray]] = {
    GL_NEVER: _DEPTH_TESTS["0"],
    GL_LESS: np.less,
    GL_EQUAL: np.equal,
    GL_LEQUAL: np.less_equal,
    GL_GREATER: np.greater,
    GL_NOTEQUAL: np.not_equal,
    GL_GEQUAL: np.greater_equal,
    GL_ALWAYS: _DEPTH_TESTS["1"],
}
DEPTH_STEPS = float((1 << 24) - 1)  # depth is held as a 24-bit unorm, as in the GL targets
GL_KEEP, GL_REPLACE, GL_INCR, GL_DECR = 0x1E00, 0x1E01, 0x1E02, 0x1E03
GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP = 0x150A, 0x8507, 0x8508
GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT = 0x8006, 0x800A, 0x800B
GL_MIN, GL_MAX = 0x8007, 0x8008


@record(frozen=True)
class Fragments:
    # F fragments that passed the pixel shader: flat pixel index (row * width + column),
    # draw-order key (earlier draws first), depth in [0, 1], RGBA colour (F, 4), and whether
    # the triangle faced the viewer (D3D: clockwise on screen).
    pixel: NDArray
    order: NDArray
    depth: NDArray
    color: NDArray
    front: NDArray


class Framebuffer:
    """Colour, depth and stencil of one render target; row 0 is the top of the image."""

    def __init__(
        self,
        size: tuple[int, int],
        clear: tuple[float, float, float, float],
        float_dtype: Any,
        rgba8: bool = False,
    ) -> None:
        width, height = size
        self.size = size
        self.rgba8 = rgba8
        colour = np.asarray(clear, dtype=np.float64)
        if rgba8:
            colour = _quantize(colour)
        self.color = np.tile(colour.astype(float_dtype), (width * height, 1))
        self.depth = np.ones(width * height)
        self.stencil = np.zeros(width * height, dtype=np.int64)

    def image(self) -> NDArray:
        """(height, width, 4): floats, or uint8 for an RGBA8 target."""
        width, height = self.size
        pixels = self.color.reshape(height, width, 4)
        if self.rgba8:
            return np.asarray(np.rint(pixels * 255), dtype=np.uint8)
        return pixels.copy()

    def merge(self, fragments: Fragments, states: PassStates) -> None:
        """Apply `fragments` in draw order with the pass's depth, stencil and blend states."""
        if len(fragments.pixel) == 0:
            return
        order = np.lexsort((fragments.order, fragments.pixel))
        pixel = fragments.pixel[order]
        first = np.flatnonzero(np.diff(pixel, prepend=-1) != 0)
        rank = np.arange(len(pixel)) - np.repeat(first, np.diff(np.append(first, len(pixel))))
        for layer in range(int(rank.max()) + 1):
            chosen = order[rank == layer]
            self._apply(
                Fragments(*(getattr(fragments, f)[chosen] for f in Fragments.__dataclass_fields__)),
                states,
            )

    def _apply(self, f: Fragments, states: PassStates) -> None:
        """One fragment per pixel at most."""
        passed = np.ones(len(f.pixel), dtype=bool)
        stencil = states.stencil
        if stencil is not None:
            stored = self.stencil[f.pixel]
            sides = [(stencil.front, f.front), (stencil.back, ~f.front)]
            stencil_pass = np.zeros(len(f.pixel), dtype=bool)
            for side, chosen in sides:
                test = _COMPARE[side.func](
                    np.full(len(f.pixel), stencil.ref & stencil.mask & 0xFF),
                    stored & stencil.mask & 0xFF,
                )
                stencil_pass |= chosen & test
            passed &= stencil_pass
        depth_pass = np.ones(len(f.pixel), dtype=bool)
        depth = np.rint(np.clip(f.depth, 0, 1) * DEPTH_STEPS) / DEPTH_STEPS
        if states.depth_test:
            depth_pass = _DEPTH_TESTS[states.depth_func](depth, self.depth[f.pixel])
        if stencil is not None:
            self._stencil_ops(f, stencil, passed, depth_pass)
        passed &= depth_pass
        pixel = f.pixel[passed]
        if states.depth_test and states.depth_write:
            self.depth[pixel] = depth[passed]
        source = f.color[passed].astype(self.color.dtype)
        destination = self.color[pixel]
        if self.rgba8:
            source = np.clip(np.nan_to_num(source, nan=0.0), 0, 1)
        result = _blend(source, destination, states, self.rgba8) if states.blend else source
        mask = np.array(states.color_masks[0], dtype=bool)
        result = np.where(mask, result, destination)
        self.color[pixel] = _quantize(result) if self.rgba8 else result

    def _stencil_ops(
        self, f: Fragments, stencil: Any, passed: NDArray, depth_pass: NDArray
    ) -> None:
        stored = self.stencil[f.pixel]
        new = stored.copy()
        for side, chosen in ((stencil.front, f.front), (stencil.back, ~f.front)):
            for op, where in (
                (side.fail, chosen & ~passed),
                (side.zfail, chosen & passed & ~depth_pass),
                (side.zpass, chosen & passed & depth_pass),
            ):
                new = np.where(where, _stencil_op(op, stored, stencil.ref), new)
        write = stencil.write_mask & 0xFF
        self.stencil[f.pixel] = (stored & ~write) | (new & write)


def _stencil_op(op: int, value: NDArray, ref: int) -> NDArray:
    ops: dict[int, Callable[[], NDArray]] = {
        GL_KEEP: lambda: value,
        0: lambda: np.zeros_like(value),
        GL_REPLACE: lambda: np.full_like(value, ref & 0xFF),
        GL_INCR: lambda: np.minimum(value + 1, 255),
        GL_DECR: lambda: np.maximum(value - 1, 0),
        GL_INVERT: lambda: ~value & 0xFF,
        GL_INCR_WRAP: lambda: (value + 1) & 0xFF,
        GL_DECR_WRAP: lambda: (value - 1) & 0xFF,
    }
    return ops.get(op, ops[GL_KEEP])()


def _factor(code: int, src: NDArray, dst: NDArray, constant: NDArray, alpha: bool) -> NDArray:
    """A blend factor (GL enum, as PassStates holds D3DBLEND) per fragment, (F, 4)."""
    ones = np.ones_like(src)
    sa, da = src[:, 3:4], dst[:, 3:4]
    factors: dict[int, Callable[[], NDArray]] = {
        0: lambda: np.zeros_like(src),
        1: lambda: ones,
        0x0300: lambda: src,
        0x0301: lambda: 1 - src,
        0x0302: lambda: sa * ones,
        0x0303: lambda: (1 - sa) * ones,
        0x0304: lambda: da * ones,
        0x0305: lambda: (1 - da) * ones,
        0x0306: lambda: dst,
        0x0307: lambda: 1 - dst,
        0x0308: lambda: ones if alpha else np.minimum(sa, 1 - da) * ones,
        0x8001: lambda: constant * ones,
        0x8002: lambda: (1 - constant) * ones,
    }
    return factors.get(code, factors[1])()


def _equation(op: int, src: NDArray, dst: NDArray, sf: NDArray, df: NDArray) -> NDArray:
    if op == GL_FUNC_SUBTRACT:
        return np.asarray(src * sf - dst * df)
    if op == GL_FUNC_REVERSE_SUBTRACT:
        return np.asarray(dst * df - src * sf)
    if op == GL_MIN:
        return np.asarray(np.minimum(src, dst))
    if op == GL_MAX:
        return np.asarray(np.maximum(src, dst))
    return np.asarray(src * sf + dst * df)


def _blend(src: NDArray, dst: NDArray, states: PassStates, rgba8: bool) -> NDArray:
    constant = np.asarray(states.blend_color, dtype=src.dtype)
    if rgba8:
        constant = np.clip(constant, 0, 1)
    src_rgb, dst_rgb, src_alpha, dst_alpha = states.blend_func
    op_rgb, op_alpha = states.blend_op
    rgb = _equation(
        op_rgb,
        src,
        dst,
        _factor(src_rgb, src, dst, constant, False),
        _factor(dst_rgb, src, dst, constant, False),
    )
    alpha = _equation(
        op_alpha,
        src,
        dst,
        _factor(src_alpha, src, dst, constant, True),
        _factor(dst_alpha, src, dst, constant, True),
    )
    return np.concatenate([rgb[:, :3], alpha[:, 3:]], axis=1)


def _quantize(color: NDArray) -> NDArray:
    """A colour as an RGBA8 target stores it: clamped, NaN as 0, rounded to n/255."""
    safe = np.clip(np.nan_to_num(np.asarray(color, dtype=np.float64), nan=0.0), 0, 1)
    return np.asarray(np.floor(safe * 255 + 0.5) / 255)


__all__ = ["Fragments", "Framebuffer", "StencilSide"]
