"""GL textures from `TextureData` — 2D, 1D (a 2D texture one texel high), 3D and cube, each with
every mip level exactly as given — and the GL sampler objects of sampler states.

moderngl (pinned at 5.13) makes level 0 only: its one call that allocates further levels,
`build_mipmaps`, also generates them, which costs more than the upload (tens of milliseconds
for a 2048x2048 texture on llvmpipe) only for the content pipeline's levels to overwrite them,
and a chain the driver generates would not be the pipeline's anyway (`content.textures`
box-filters odd sizes exactly, a driver filters as it likes). So each further level is
allocated and written in one `glTexImage2D`/`glTexImage3D` (`runtime.gl`) and GL is told the
level range; nothing is generated. Sampler address modes moderngl cannot say (mirror, mirror
once, one mode per axis) and the lod bias are set the same way.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np

from fxcompat.content import TextureData
from fxcompat.content.textures import SizedTexture, black_texture, check_dimension
from fxcompat.diagnostics import Code, FxError
from fxcompat.runtime.gl import gl as runtime_gl
from fxcompat.runtime.states import GL_MIRROR_CLAMP_TO_EDGE, SamplerSettings

__all__ = ["GpuTexture", "check_dimension", "make_sampler", "set_level_range", "upload_texture"]


GL_TEXTURE0 = 0x84C0
GL_TEXTURE_2D = 0x0DE1
GL_TEXTURE_3D = 0x806F
GL_TEXTURE_CUBE_MAP = 0x8513
GL_TEXTURE_CUBE_MAP_POSITIVE_X = 0x8515  # the six faces follow in CUBE_FACES order
GL_RGBA, GL_RGBA8 = 0x1908, 0x8058  # moderngl's format for 4 components of dtype "f1"
GL_UNSIGNED_BYTE = 0x1401
GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL = 0x813C, 0x813D
GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR = 0x2601, 0x2703
GL_TEXTURE_WRAP = (0x2802, 0x2803, 0x8072)  # S, T, R: D3D's U, V, W
GL_TEXTURE_LOD_BIAS = 0x8501
_MIRROR_ONCE_EXTENSIONS = ("GL_ARB_texture_mirror_clamp_to_edge", "GL_EXT_texture_mirror_clamp")


@runtime_checkable
class GpuTexture(SizedTexture, Protocol):
    """A texture already on the GPU, such as a `RenderTarget`: a texture parameter can take it
    as its value (as XNA samples a RenderTarget2D) and it is bound without an upload."""

    @property
    def texture(self) -> Any: ...


def upload_texture(ctx: Any, data: TextureData | None, dimension: str = "2D") -> Any:
    """A GL texture of `data` for a sampler of `dimension`; None is one opaque black texel."""
    if data is None:
        data = black_texture(dimension)
    levels = [np.ascontiguousarray(level) for level in data.levels]
    base = levels[0]
    if data.dimension == "3D":
        depth, height, width = base.shape[:3]
        texture = ctx.texture3d((width, height, depth), 4, base.tobytes())
    elif data.dimension == "CUBE":
        texture = ctx.texture_cube((base.shape[2], base.shape[1]), 4, base.tobytes())
    else:
        texture = ctx.texture((base.shape[1], base.shape[0]), 4, base.tobytes())
    _add_levels(ctx, texture, data.dimension, levels[1:])
    return texture


def set_level_range(ctx: Any, texture: Any, target: int, count: int) -> None:
    """Tell GL that `texture`, a `target` texture (GL_TEXTURE_2D, _3D or _CUBE_MAP), has
    levels 0 to `count` - 1, so one with fewer levels than a full chain is complete (GL samples
    an incomplete texture as black under a mip filter, where D3D reads the levels there are),
    and give it the filters moderngl's `build_mipmaps` would leave (a sampler object, which
    every pass binds, overrides them)."""
    gl = runtime_gl()
    gl.glActiveTexture(GL_TEXTURE0 + ctx.default_texture_unit)  # moderngl's unit for set-up
    gl.glBindTexture(target, texture.glo)
    gl.glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0)
    gl.glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, count - 1)
    texture.filter = (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR)


def make_sampler(ctx: Any, settings: SamplerSettings) -> Any:
    """A GL sampler object with `settings`' filters, anisotropy, border and address modes."""
    if GL_MIRROR_CLAMP_TO_EDGE in settings.address and not _has_mirror_once(ctx):
        raise FxError.at(
            Code.UNSUPPORTED,
            "Address = MirrorOnce needs OpenGL 4.4 or GL_ARB_texture_mirror_clamp_to_edge, "
            "which this driver lacks",
        )
    sampler = ctx.sampler(
        filter=(settings.min_filter, settings.mag_filter),
        anisotropy=settings.anisotropy,
        min_lod=settings.min_lod,
        max_lod=settings.max_lod,
    )
    if settings.border is not None:
        sampler.border_color = settings.border
    gl = runtime_gl()
    # moderngl (pinned at 5.13) keeps a Sampler's GL name in `_glo` and, unlike for textures,
    # has no public `glo` for it.
    name = sampler._glo
    for pname, mode in zip(GL_TEXTURE_WRAP, settings.address, strict=True):
        gl.glSamplerParameteri(name, pname, mode)
    if settings.lod_bias:
        gl.glSamplerParameterf(name, GL_TEXTURE_LOD_BIAS, settings.lod_bias)
    return sampler


def _has_mirror_once(ctx: Any) -> bool:
    return bool(ctx.version_code >= 440 or set(_MIRROR_ONCE_EXTENSIONS) & set(ctx.extensions))


def _add_levels(ctx: Any, texture: Any, dimension: str, levels: list[np.ndarray]) -> None:
    """Allocate and write levels 1, 2, ... of `texture` (level 0 made by moderngl) from
    `levels`, on moderngl's set-up unit, so no unit a pass draws with changes binding."""
    target = {"3D": GL_TEXTURE_3D, "CUBE": GL_TEXTURE_CUBE_MAP}.get(dimension, GL_TEXTURE_2D)
    set_level_range(ctx, texture, target, 1 + len(levels))
    gl = runtime_gl()
    for index, level in enumerate(levels, start=1):
        if dimension == "3D":
            depth, height, width = level.shape[:3]
            gl.glTexImage3D(GL_TEXTURE_3D, index, GL_RGBA8, width, height, depth, 0, GL_RGBA,
                            GL_UNSIGNED_BYTE, level.ctypes.data)  # fmt: skip
        elif dimension == "CUBE":
            size = level.shape[1]
            for face in range(6):
                pixels = np.ascontiguousarray(level[face])
                gl.glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, index, GL_RGBA8, size,
                                size, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels.ctypes.data)  # fmt: skip
        else:
            height, width = level.shape[:2]
            gl.glTexImage2D(GL_TEXTURE_2D, index, GL_RGBA8, width, height, 0, GL_RGBA,
                            GL_UNSIGNED_BYTE, level.ctypes.data)  # fmt: skip
