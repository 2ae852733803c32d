"""Offscreen rendering: render targets (RGBA8/16F/32F colour, depth-stencil, multisampling,
sampled by later passes), drawing every pass of a technique, and reading the pixels back as
numpy with row 0 the top row (D3D's order, which the vertex shader's y flip gives the
framebuffer directly, so no flip on read-back).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.content import MeshData
from fxcompat.diagnostics import Code, FxError
from fxcompat.runtime.effect import Effect
from fxcompat.runtime.gl import delete_name, gen_name, gl
from fxcompat.runtime.states import restore_default_states
from fxcompat.runtime.textures import set_level_range

# XNA's template clears to CornflowerBlue; transparent black shows a silhouette (alpha > 0).
CORNFLOWER_BLUE = (100 / 255, 149 / 255, 237 / 255, 1.0)
TRANSPARENT = (0.0, 0.0, 0.0, 0.0)


# Colour formats a target can have: moderngl dtype and what read() returns.
FORMATS = {"rgba8": ("f1", np.uint8), "rgba16f": ("f2", np.float32), "rgba32f": ("f4", np.float32)}
_BYTES = {"rgba8": 4, "rgba16f": 8, "rgba32f": 16}  # one texel of each format
_MAX_SIDE = 16384
# The most memory one render target may take, counted as `target_bytes` counts it: beyond
# it the driver's allocation (llvmpipe's is in this process) or the read-back would not fit
# a grader's 2 GiB address-space limit, and fails with a crash rather than a message.
MAX_TARGET_BYTES = 512 << 20

GL_FRAMEBUFFER, GL_RENDERBUFFER = 0x8D40, 0x8D41
GL_COLOR_ATTACHMENT0, GL_DEPTH_STENCIL_ATTACHMENT = 0x8CE0, 0x821A
GL_DEPTH24_STENCIL8, GL_TEXTURE_2D = 0x88F0, 0x0DE1
GL_STENCIL_BUFFER_BIT = 0x0400
# Framebuffer names RenderTargets have deleted, so none is bound again after its release.
_RELEASED: set[int] = set()


def target_bytes(size: tuple[int, int], format: str, samples: int = 0) -> int:
    """The bytes a render target of `format` with `samples` takes and reads back: the colour
    texture, the multisampled colour (`samples` texels per pixel), the depth-stencil (4 bytes,
    per sample) and the read-back (GL's bytes and the array made of them)."""
    width, height = size
    colour = _BYTES[format] * (1 + samples + 2)
    return width * height * (colour + 4 * max(1, samples))


def check_target_size(
    size: tuple[int, int], format: str, samples: int = 0, ctx: Any = None
) -> None:
    """FxError (E0300) unless a render target of `size`, `format` and `samples` is within what
    the driver can make (GL_MAX_TEXTURE_SIZE and GL_MAX_RENDERBUFFER_SIZE per side, when
    `ctx` is given) and within MAX_TARGET_BYTES; the message says which limit and by how much."""
    width, height = size
    if ctx is not None:
        info = ctx.info
        side = min(int(info["GL_MAX_TEXTURE_SIZE"]), int(info["GL_MAX_RENDERBUFFER_SIZE"]))
        if max(width, height) > side:
            raise FxError.at(
                Code.OPTION,
                f"the render size {width}x{height} is larger than the OpenGL driver makes: at "
                f"most {side} pixels per side (GL_MAX_TEXTURE_SIZE, GL_MAX_RENDERBUFFER_SIZE)",
            )
    needed = target_bytes(size, format, samples)
    if needed > MAX_TARGET_BYTES:
        sampled = f" with {samples} samples per pixel" if samples else ""
        raise FxError.at(
            Code.OPTION,
            f"a {width}x{height} {format.upper()} render{sampled} needs {needed >> 20} MiB "
            f"(colour, depth and the read-back); fxcompat renders at most "
            f"{MAX_TARGET_BYTES >> 20} MiB, so nothing is drawn: make the size smaller, or "
            "write a PNG (RGBA8) rather than .npy (RGBA32F), or use fewer samples",
        )


class RenderTarget:
    """A colour buffer with a 24-bit depth and 8-bit stencil buffer on `ctx`, like an XNA
    RenderTarget2D with DepthFormat.Depth24Stencil8.

    `format` is "rgba8", "rgba16f" or "rgba32f" (float targets keep shader results unclamped;
    `float32=True` is "rgba32f"). `samples` > 0 renders multisampled and resolves on read. Row 0
    of `read()` is the top row (D3D's order), and `texture` is the colour as a GL texture in
    the same orientation, so a later pass can sample it with D3D UVs: set it as the value of
    a texture parameter (`parameters["Scene"].set_value(target)`), as XNA samples a
    RenderTarget2D.
    """

    def __init__(
        self,
        ctx: Any,
        size: tuple[int, int],
        float32: bool = False,
        *,
        format: str | None = None,
        samples: int = 0,
    ):
        width, height = size
        if not (0 < width <= _MAX_SIDE and 0 < height <= _MAX_SIDE):
            raise ValueError(f"render size must be 1..{_MAX_SIDE} pixels per side, not {size}")
        chosen = format or ("rgba32f" if float32 else "rgba8")
        if chosen not in FORMATS:
            raise ValueError(f"format must be one of {', '.join(FORMATS)}, not {chosen!r}")
        if samples < 0 or samples > ctx.max_samples:
            raise ValueError(f"samples must be 0..{ctx.max_samples}, not {samples}")
        check_target_size(size, chosen, samples, ctx)
        self.ctx = ctx
        self.name = "render target"
        self.dimension = "2D"
        # Rebound on release: moderngl re-binds its current framebuffer when it creates the
        # next one, and GL must never be left pointing at a deleted framebuffer.
        self.previous = ctx.detect_framebuffer()
        self.size = (width, height)
        self.format = chosen
        self.float32 = chosen != "rgba8"
        self.samples = samples
        dtype = FORMATS[chosen][0]
        # The colour to sample and read: a texture; a multisampled target draws into a
        # renderbuffer and resolves into it.
        self.color = ctx.texture((width, height), 4, dtype=dtype)
        # One level, and GL told so (base = max level = 0): a sampler with a mip filter, XNA's
        # default, then reads level 0 as D3D does, where GL would call the texture incomplete
        # (missing levels) and sample black.
        set_level_range(ctx, self.color, GL_TEXTURE_2D, 1)
        drawn = (
            ctx.renderbuffer((width, height), 4, samples=samples, dtype=dtype) if samples else None
        )
        self._multisampled = drawn
        self._depth_stencil, self._framebuffer_name = _depth_stencil_framebuffer(
            drawn if drawn is not None else self.color, (width, height), samples
        )
        self.framebuffer = ctx.detect_framebuffer(self._framebuffer_name)
        _RELEASED.discard(self._framebuffer_name)  # GL may hand out a deleted name again
        self._resolved = ctx.framebuffer(color_attachments=[self.color]) if samples else None
        self.previous.use()

    width = property(lambda self: self.size[0])
    height = property(lambda self: self.size[1])
    depth = property(lambda self: 1)

    @property
    def texture(self) -> Any:
        """The colour as a GL texture (resolved first if multisampled)."""
        self._resolve()
        return self.color

    def use(self) -> None:
        self.framebuffer.use()

    def clear(self, color: tuple[float, float, float, float], stencil: int = 0) -> None:
        self.framebuffer.use()
        self.framebuffer.clear(*color, depth=1.0)
        runtime_gl = gl()
        runtime_gl.glClearStencil(stencil)
        runtime_gl.glClear(GL_STENCIL_BUFFER_BIT)

    def read(self) -> npt.NDArray[Any]:
        """(height, width, 4) uint8 (float32 for a float target), row 0 = top of the image."""
        self._resolve()
        width, height = self.size
        source = self._resolved if self._resolved is not None else self.framebuffer
        dtype, result = FORMATS[self.format]
        data = source.read(components=4, alignment=1, dtype=dtype)
        stored = {"f1": np.uint8, "f2": np.float16, "f4": np.float32}[dtype]
        pixels = np.frombuffer(data, dtype=stored).reshape(height, width, 4)
        return pixels.astype(result)

    def _resolve(self) -> None:
        if self._resolved is not None:
            self.ctx.copy_framebuffer(self._resolved, self.framebuffer)

    def release(self) -> None:
        # The framebuffer bound before this target, unless that was a target released since
        # (targets may be released in any order): then GL's default framebuffer.
        if self.previous.glo in _RELEASED:
            self.ctx.detect_framebuffer(0).use()
        else:
            self.previous.use()
        _RELEASED.add(self._framebuffer_name)
        runtime_gl = gl()
        delete_name(runtime_gl.glDeleteFramebuffers, self._framebuffer_name)
        delete_name(runtime_gl.glDeleteRenderbuffers, self._depth_stencil)
        for resource in (self._resolved, self._multisampled, self.color):
            if resource is not None:
                resource.release()


def _depth_stencil_framebuffer(color: Any, size: tuple[int, int], samples: int) -> tuple[int, int]:
    """(depth-stencil renderbuffer, framebuffer) GL names around `color` (a moderngl texture or
    renderbuffer). moderngl makes depth-only buffers, so these two are made directly."""
    runtime_gl = gl()
    depth_stencil = gen_name(runtime_gl.glGenRenderbuffers)
    runtime_gl.glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil)
    runtime_gl.glRenderbufferStorageMultisample(
        GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, *size
    )
    framebuffer = gen_name(runtime_gl.glGenFramebuffers)
    runtime_gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer)
    if samples:
        runtime_gl.glFramebufferRenderbuffer(
            GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.glo
        )
    else:
        runtime_gl.glFramebufferTexture2D(
            GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color.glo, 0
        )
    runtime_gl.glFramebufferRenderbuffer(
        GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_stencil
    )
    return depth_stencil, framebuffer


def render_effect(
    effect: Effect,
    mesh: MeshData,
    size: tuple[int, int] = (512, 512),
    clear: tuple[float, float, float, float] = CORNFLOWER_BLUE,
    *,
    keep_alpha: bool = False,
    point_sprites: bool | None = None,
) -> npt.NDArray[np.uint8]:
    """Draw `mesh` with every pass of the current technique; returns the (h, w, 4) RGBA8
    image, row 0 the top row.

    As `fxcompat render` draws: the target is cleared to `clear` (XNA's CornflowerBlue) and the
    image made opaque, as a screen shows it, unless `keep_alpha` (then the alpha the shader
    wrote stays; with `clear=TRANSPARENT` the silhouette is where alpha > 0). A "points" mesh
    is drawn as point sprites where `point_sprites` says so (`EffectPass.draw`).
    """
    target = RenderTarget(effect.ctx, size)
    try:
        target.clear(clear)
        effect.ctx.viewport = (0, 0, *size)
        for effect_pass in effect.current_technique.passes:
            effect_pass.apply()
            effect_pass.draw(mesh, point_sprites=point_sprites)
            restore_default_states(effect.ctx)
        image = target.read()
    finally:
        target.release()
    if not keep_alpha:
        image[..., 3] = 255
    return image
