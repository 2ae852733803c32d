"""GL textures from `TextureData` — 2D, 1D (a 2D texture one texel high), 3D and cube, each with
every mip level exactly as given — and the GL sampler objects of sampler states.

moderngl uploads level 0 of 3D and cube textures but has no call for their other levels, and a
mip chain the driver generates would not be the content pipeline's (`content.textures`
box-filters odd sizes exactly, a driver filters as it likes). So after moderngl allocates the
chain, the remaining levels are written with `glTexSubImage3D`/`glTexSubImage2D` (`runtime.gl`).
Sampler address modes moderngl cannot say (mirror, mirror once, one mode per axis) and the lod
bias are set the same way.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np

from fxcompat.content import TextureData
from fxcompat.content.textures import SizedTexture, black_texture, check_dimension
from fxcompat.diagnostics import Code, FxError
from fxcompat.runtime.gl import gl as runtime_gl
from fxcompat.runtime.states import GL_MIRROR_CLAMP_TO_EDGE, SamplerSettings

__all__ = ["GpuTexture", "check_dimension", "make_sampler", "upload_texture"]


GL_TEXTURE0 = 0x84C0
GL_TEXTURE_3D = 0x806F
GL_TEXTURE_CUBE_MAP = 0x8513
GL_TEXTURE_CUBE_MAP_POSITIVE_X = 0x8515  # the six faces follow in CUBE_FACES order
GL_RGBA = 0x1908
GL_UNSIGNED_BYTE = 0x1401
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
    # Allocates the chain and sets the base and max level, so a texture with fewer levels than
    # a full chain is complete (GL samples an incomplete texture as black under a mip filter).
    texture.build_mipmaps(0, len(levels) - 1)
    for index, level in enumerate(levels[1:], start=1):
        _write_level(texture, data.dimension, index, level)
    return texture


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


def _write_level(texture: Any, dimension: str, index: int, level: np.ndarray) -> None:
    if dimension in ("1D", "2D"):
        texture.write(level.tobytes(), level=index)
        return
    gl = runtime_gl()
    gl.glActiveTexture(GL_TEXTURE0)
    if dimension == "3D":
        depth, height, width = level.shape[:3]
        gl.glBindTexture(GL_TEXTURE_3D, texture.glo)
        gl.glTexSubImage3D(GL_TEXTURE_3D, index, 0, 0, 0, width, height, depth, GL_RGBA,
                           GL_UNSIGNED_BYTE, level.ctypes.data)  # fmt: skip
    else:
        size = level.shape[1]
        gl.glBindTexture(GL_TEXTURE_CUBE_MAP, texture.glo)
        for face in range(6):
            pixels = np.ascontiguousarray(level[face])
            gl.glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, index, 0, 0, size, size,
                               GL_RGBA, GL_UNSIGNED_BYTE, pixels.ctypes.data)  # fmt: skip
    gl.glBindTexture(GL_TEXTURE_3D if dimension == "3D" else GL_TEXTURE_CUBE_MAP, 0)
