"""Offscreen rendering: a colour + depth framebuffer, drawing every pass of a technique, and
reading the pixels back as numpy with row 0 the top row (D3D's order, which the vertex shader's
y flip gives the framebuffer directly, so no flip on read-back).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.content import MeshData
from fxcompat.runtime.effect import Effect
from fxcompat.runtime.states import restore_default_states

# XNA's template clears to CornflowerBlue; tests use transparent black so the silhouette shows.
CORNFLOWER_BLUE = (100 / 255, 149 / 255, 237 / 255, 1.0)


class RenderTarget:
    """An RGBA colour buffer (RGBA8, or RGBA32F with `float32=True`: shader results unclamped
    and unrounded, for checking numbers) with a 24-bit depth buffer on `ctx`."""

    def __init__(self, ctx: Any, size: tuple[int, int], float32: bool = False):
        width, height = size
        if not (0 < width <= 16384 and 0 < height <= 16384):
            raise ValueError(f"render size must be 1..16384 pixels per side, not {size}")
        self.ctx = ctx
        # Rebound on release: moderngl re-binds its current framebuffer when it creates the
        # next one, and GL must never be left pointing at a deleted framebuffer.
        self.previous = ctx.detect_framebuffer()
        self.size = (width, height)
        self.float32 = float32
        self.color = ctx.renderbuffer((width, height), 4, dtype="f4" if float32 else "f1")
        self.depth = ctx.depth_renderbuffer((width, height))
        self.framebuffer = ctx.framebuffer(
            color_attachments=[self.color], depth_attachment=self.depth
        )

    def clear(self, color: tuple[float, float, float, float]) -> None:
        self.framebuffer.use()
        self.framebuffer.clear(*color, depth=1.0)

    def read(self) -> npt.NDArray[Any]:
        """(height, width, 4) uint8 (float32 for a float target), row 0 = top of the image."""
        width, height = self.size
        if self.float32:
            data = self.framebuffer.read(components=4, alignment=1, dtype="f4")
            return np.frombuffer(data, dtype=np.float32).reshape(height, width, 4).copy()
        data = self.framebuffer.read(components=4, alignment=1)
        return np.frombuffer(data, dtype=np.uint8).reshape(height, width, 4).copy()

    def release(self) -> None:
        self.previous.use()
        for resource in (self.framebuffer, self.color, self.depth):
            resource.release()


def render_effect(
    effect: Effect,
    mesh: MeshData,
    size: tuple[int, int] = (512, 512),
    clear: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0),
) -> npt.NDArray[np.uint8]:
    """Draw `mesh` with every pass of the current technique; returns the RGBA image."""
    target = RenderTarget(effect.ctx, size)
    try:
        target.clear(clear)
        effect.ctx.viewport = (0, 0, *size)
        for effect_pass in effect.current_technique.passes:
            effect_pass.apply()
            effect_pass.draw(mesh)
            restore_default_states(effect.ctx)
        return target.read()
    finally:
        target.release()
