"""Textures: the `TextureData` record, the image importer, mipmaps and height-to-normal maps.

This module owns the pixel side of the content pipeline, in D3D orientation: row 0 of every
level is the top row of the image, which is where D3D texture coordinate v = 0 lies, so a
texture is uploaded top row first and sampled with D3D UVs unchanged. It implements the
lecture's texture-processor settings that need pixels (Color Key, Premultiply, Resize to power
of two, Generate Mipmap; `fxcompat.content.processors.process_texture` chains them) and the
lecture's normal map from a height map ("b_u, b_v from neighbour differences").
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import field
from os import PathLike
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fxcompat.diagnostics import Code, FxError
from fxcompat.files import load_check
from fxcompat.records import record

U8 = NDArray[np.uint8]
F64 = NDArray[np.float64]

GREEN_CONVENTIONS = ("directx", "opengl")
MAX_TEXTURE_BYTES = 256 << 20  # the bytes of an image file read as a texture

# The largest image fxcompat decodes, checked from the file's header before any pixel is
# decoded (a few KiB of PNG can claim gigabytes): at most MAX_TEXTURE_PIXELS texels, XNA's
# Reach limit of 2048 x 2048, and at most MAX_TEXTURE_SIDE per side (llvmpipe's
# GL_MAX_TEXTURE_SIZE). A texture that size is 16 MiB of bytes; processing it (float64
# texels, the mip chain) and the reference renderer's float copy of its chain take a few
# hundred MiB, so a render with one fits a grader's 2 GiB address-space limit.
MAX_TEXTURE_SIDE = 16384
MAX_TEXTURE_PIXELS = 2048 * 2048


# A texture's dimension, as HLSL spells it (texture1D ... textureCUBE), and the axes of one of
# its levels that are image axes: each mip level halves those.
DIMENSIONS = ("1D", "2D", "3D", "CUBE")
_MIP_AXES = {"1D": (1,), "2D": (0, 1), "3D": (0, 1, 2), "CUBE": (1, 2)}
_LEVEL_SHAPE = {"1D": "(1, w, 4)", "2D": "(h, w, 4)", "3D": "(d, h, w, 4)", "CUBE": "(6, s, s, 4)"}
CUBE_FACES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")


@record(frozen=True, slots=True, eq=False)
class TextureData:
    # levels: the mip chain, level 0 first, each uint8 RGBA with row 0 the top row (v = 0):
    #   2D (h, w, 4); 1D (1, w, 4); 3D (d, h, w, 4) with slice 0 at w = 0;
    #   CUBE (6, s, s, 4), faces in CUBE_FACES order (D3DCUBEMAP_FACES and GL's order).
    # Each level after the first halves the image axes of the one before (rounded down, at
    # least 1), as D3D and GL lay out a mip chain.
    # name: what messages call the texture (the file name for a loaded one).
    levels: tuple[U8, ...]
    name: str = field(default="texture")
    dimension: str = field(default="2D")

    def __post_init__(self) -> None:
        if self.dimension not in DIMENSIONS:
            raise ValueError(f"dimension must be one of {DIMENSIONS}, not {self.dimension!r}")
        if not self.levels:
            raise ValueError("TextureData needs at least one level")
        for index, level in enumerate(self.levels):
            self._check_level(level)
            if index and level.shape != _halved(self.levels[index - 1].shape, self.dimension):
                raise ValueError(
                    f"mip level {index} is {level.shape[:-1]}, not half of level {index - 1}"
                )

    def _check_level(self, level: U8) -> None:
        shape = _LEVEL_SHAPE[self.dimension]
        ndim = 4 if self.dimension in ("3D", "CUBE") else 3
        if level.dtype != np.uint8 or level.ndim != ndim or level.shape[-1] != 4:
            raise ValueError(f"{self.dimension} texture levels must be {shape} uint8, "
                             f"got {level.shape} {level.dtype}")  # fmt: skip
        if min(level.shape) == 0:
            raise ValueError("texture levels must not be empty")
        if self.dimension == "1D" and level.shape[0] != 1:
            raise ValueError(f"1D texture levels must be (1, w, 4), got {level.shape}")
        if self.dimension == "CUBE" and (level.shape[0] != 6 or level.shape[1] != level.shape[2]):
            raise ValueError(f"cube texture levels must be six square faces, got {level.shape}")

    @property
    def width(self) -> int:
        return int(self.levels[0].shape[-2])

    @property
    def height(self) -> int:
        return int(self.levels[0].shape[-3])

    @property
    def depth(self) -> int:
        """Slices of a 3D texture (1 for the others)."""
        return int(self.levels[0].shape[0]) if self.dimension == "3D" else 1


class SizedTexture(Protocol):
    """What `check_dimension` reads of a texture: a `TextureData`, or a render target."""

    @property
    def name(self) -> str: ...

    @property
    def dimension(self) -> str: ...

    @property
    def width(self) -> int: ...

    @property
    def height(self) -> int: ...

    @property
    def depth(self) -> int: ...


# What each sampler dimension accepts: a 2D sampler reads a 1D texture (it is one), and a 1D
# sampler reads any 2D image one texel high (a ramp loaded from a 256x1 PNG).
_ACCEPTS = {"1D": ("1D", "2D"), "2D": ("2D", "1D"), "3D": ("3D",), "CUBE": ("CUBE",)}
_SPELLED = {"1D": "a 1D", "2D": "a 2D", "3D": "a 3D (volume)", "CUBE": "a cube"}


def check_dimension(data: SizedTexture, dimension: str, parameter: str) -> None:
    """FxError (E0200) unless a sampler of `dimension` can read `data` (the rule both the GL
    runtime and the reference renderer bind textures by)."""
    fits = data.dimension in _ACCEPTS[dimension]
    if fits and dimension == "1D" and data.height != 1:
        fits = False
    if not fits:
        depth = f"x{data.depth}" if data.dimension == "3D" else ""
        raise FxError.at(
            Code.PARAMETER,
            f"texture parameter {parameter!r} is read as {_SPELLED[dimension]} texture, but "
            f"{data.name!r} is {_SPELLED[data.dimension]} texture "
            f"({data.width}x{data.height}{depth})",
        )


def black_texture(dimension: str) -> TextureData:
    """What an unset texture parameter samples: one opaque black texel of `dimension` (the
    GL runtime and the reference renderer both bind it)."""
    shape = {"1D": (1, 1), "2D": (1, 1), "3D": (1, 1, 1), "CUBE": (6, 1, 1)}[dimension]
    texel = np.array([0, 0, 0, 255], dtype=np.uint8)
    return TextureData((np.broadcast_to(texel, (*shape, 4)).copy(),), "unset", dimension)


def _halved(shape: tuple[int, ...], dimension: str) -> tuple[int, ...]:
    axes = _MIP_AXES[dimension]
    return tuple(max(1, n // 2) if axis in axes else n for axis, n in enumerate(shape))


def make_texture(
    pixels: ArrayLike,
    dimension: str = "2D",
    *,
    generate_mipmaps: bool = True,
    name: str = "texture",
) -> TextureData:
    """A texture from level-0 pixels: (w, 4) or (1, w, 4) for 1D, (h, w, 4) for 2D,
    (d, h, w, 4) for 3D, (6, s, s, 4) faces +X -X +Y -Y +Z -Z for a cube; uint8 RGBA.

    >>> make_texture(np.zeros((8, 8, 8, 4), np.uint8), "3D").levels[1].shape
    (4, 4, 4, 4)
    """
    base = np.asarray(pixels)
    if dimension == "1D" and base.ndim == 2:
        base = base[None]
    if base.dtype != np.uint8:
        raise ValueError(f"texture pixels must be uint8, got {base.dtype}")
    first = TextureData((np.array(base, copy=True),), name, dimension)
    if not generate_mipmaps:
        return first
    return TextureData(_mip_chain(first.levels[0], dimension), name, dimension)


def load_texture(path: str | PathLike[str], *, generate_mipmaps: bool = True) -> TextureData:
    """Load an image file (PNG, JPEG, BMP, or anything else Pillow reads) as RGBA.

    Greyscale, palette and RGB images are converted to RGBA (opaque where the file has no
    alpha); 16-bit greyscale is scaled to 8 bits rather than clipped.

    Args:
        path: the image file.
        generate_mipmaps: build the full mip chain down to 1x1 (XNA's "Generate Mipmap").

    Returns:
        The texture, named after the file, with one level or the full chain.

    Raises:
        FxError: (code E0101) if the file is missing or is not a readable image.
    """
    rgba = load_image(path)
    levels = _mip_chain(rgba, "2D") if generate_mipmaps else (rgba,)
    return TextureData(levels=levels, name=Path(path).name)


def load_cube_texture(
    faces: Sequence[str | PathLike[str]], *, generate_mipmaps: bool = True
) -> TextureData:
    """A cube texture from six square image files of one size, in D3D's face order +X, -X,
    +Y, -Y, +Z, -Z (`CUBE_FACES`), each with row 0 at its top (t = 0), as D3D stores faces.

    Raises:
        FxError: (code E0101) if a file is unreadable, there are not six, or their sizes
            differ or are not square.
    """
    paths = [Path(p) for p in faces]
    if len(paths) != 6:
        raise FxError.at(Code.TEXTURE, f"a cube texture needs 6 face images "
                         f"({', '.join(CUBE_FACES)}), not {len(paths)}")  # fmt: skip
    images = [load_image(p) for p in paths]
    first = images[0].shape
    for path, image in zip(paths, images, strict=True):
        if image.shape != first or image.shape[0] != image.shape[1]:
            raise FxError.at(Code.TEXTURE, f"cube face {str(path)!r} is {image.shape[1]}x"
                             f"{image.shape[0]}; the faces must be square and all "
                             f"{first[1]}x{first[0]}")  # fmt: skip
    name = paths[0].name
    return make_texture(np.stack(images), "CUBE", generate_mipmaps=generate_mipmaps, name=name)


def load_image(path: str | PathLike[str]) -> U8:
    """The pixels of an image file as (h, w, 4) uint8 RGBA, row 0 the top row, converted as
    `load_texture` converts them, before any processing.

    Raises:
        FxError: (code E0101) if the file is missing or is not a readable image.
    """
    file = Path(path)
    shown = str(path)
    # Pillow opens the file itself: only a regular file, checked before it does
    load_check(file, shown, MAX_TEXTURE_BYTES, "a texture file", Code.TEXTURE, "texture")
    return _read_rgba(file, shown)


def _read_rgba(file: Path, shown: str) -> U8:
    """(h, w, 4) uint8 RGBA pixels of an image file, top row first; FxError if unreadable or
    larger than the texture limits (judged from the header, before decoding)."""
    from PIL import Image  # imported here: only texture loading needs Pillow

    try:
        with _own_size_check(Image), Image.open(file) as opened:
            check_image_size(shown, *opened.size)
            opened.load()
            image: Image.Image = opened
            if image.mode in ("I;16", "I;16B", "I;16L", "I"):
                # Pillow's I -> L conversion clips at 255; scale the 16-bit range instead.
                wide = np.asarray(image, dtype=np.float64) / 257.0
                image = Image.fromarray(np.clip(np.rint(wide), 0, 255).astype(np.uint8), "L")
            rgba = np.array(image.convert("RGBA"), dtype=np.uint8)
    except (Image.DecompressionBombError, Image.DecompressionBombWarning) as exc:
        # Not reached while our own, lower, limit is checked first; kept so that a plugin
        # checking during decoding still gives a plain message.
        message = f"cannot load texture {shown!r}: it is larger than fxcompat decodes"
        raise FxError.at(Code.TEXTURE, message) from exc
    except (OSError, ValueError, SyntaxError) as exc:  # Pillow's errors for broken images
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise FxError.at(Code.TEXTURE, f"cannot load texture {shown!r}: {reason}") from exc
    if rgba.size == 0:
        raise FxError.at(Code.TEXTURE, f"cannot load texture {shown!r}: the image is empty")
    return rgba


def check_image_size(shown: str, width: int, height: int) -> None:
    """FxError (E0101) naming the file and its size when an image is larger than
    MAX_TEXTURE_SIDE per side or MAX_TEXTURE_PIXELS in all."""
    if max(width, height) <= MAX_TEXTURE_SIDE and width * height <= MAX_TEXTURE_PIXELS:
        return
    raise FxError.at(
        Code.TEXTURE,
        f"cannot load texture {shown!r}: its header says {width}x{height} pixels; fxcompat "
        f"decodes images of at most {MAX_TEXTURE_PIXELS} pixels (2048x2048, XNA's Reach "
        f"limit) and {MAX_TEXTURE_SIDE} per side, so it is not decoded",
    )


@contextmanager
def _own_size_check(image_module: Any) -> Iterator[None]:
    """Pillow's decompression-bomb check off (and its warning an error) while an image is
    opened: `check_image_size`, far lower, takes its place, with a message naming the file."""
    kept = image_module.MAX_IMAGE_PIXELS
    image_module.MAX_IMAGE_PIXELS = None
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", image_module.DecompressionBombWarning)
            yield
    finally:
        image_module.MAX_IMAGE_PIXELS = kept


# --- mipmaps -----------------------------------------------------------------------------------


def generate_mipmaps(rgba: ArrayLike, dimension: str = "2D") -> tuple[U8, ...]:
    """The mip chain of a texture's level 0, level 0 first, down to one texel.

    Each level halves the image axes of the one before (rounded down, at least 1), as in D3D:
    width and height, and depth for a 3D texture; a cube's six faces each. A texel of the
    smaller level is the area average (a box filter in float64) of the part of the larger level
    it covers, so odd sizes are filtered exactly: going from 5 to 2 columns, each new pixel
    averages 2.5 old ones. Channels are filtered independently on their stored values (no
    premultiplication or sRGB decoding, as XNA's content pipeline does) and rounded to nearest.

    Args:
        rgba: level 0 as uint8 in `TextureData`'s layout for `dimension` ((h, w, 4) for 2D).
        dimension: "1D", "2D", "3D" or "CUBE".

    Returns:
        Tuple of levels; level 0 is a copy of `rgba`.

    >>> [level.shape[:2] for level in generate_mipmaps(np.zeros((3, 5, 4), np.uint8))]
    [(3, 5), (1, 2), (1, 1)]
    """
    return make_texture(rgba, dimension).levels


def _mip_chain(base: U8, dimension: str) -> tuple[U8, ...]:
    """Level 0 (a copy) and every smaller level, each box-filtered from the level above it."""
    axes = _MIP_AXES[dimension]
    levels = [np.array(base, dtype=np.uint8, copy=True)]
    # The first halving reads the bytes themselves (a byte times a float64 weight is the same
    # float64 product), so level 0 is never held as float64 beside its first halving.
    current: NDArray[Any] = levels[0]
    while any(current.shape[axis] > 1 for axis in axes):
        # Filtering the float level keeps rounding from accumulating down the chain.
        for axis in axes:
            current = _halve_axis(current, axis)
        levels.append(texels(current))
    return tuple(levels)


def _halve_axis(image: NDArray[Any], axis: int) -> F64:
    """Box-filter `image` (float64, or uint8 bytes) along `axis` to max(1, size // 2)
    samples, in float64 (see `_box_taps`)."""
    index, weight = _box_taps(image.shape[axis])
    shape = [1] * image.ndim
    shape[axis] = len(index)
    # Three taps, each one vectorized gather along the axis, summed in place: one tap's
    # temporary at a time rather than three (the same sums, in the same order).
    result = _tap(image, index[:, 0], weight[:, 0].reshape(shape), axis)
    for tap in (1, 2):
        result += _tap(image, index[:, tap], weight[:, tap].reshape(shape), axis)
    return result


def _tap(image: NDArray[Any], index: NDArray[np.int64], weight: F64, axis: int) -> F64:
    """`image` gathered at `index` along `axis`, times `weight`, as float64."""
    taken = np.take(image, index, axis=axis)
    if taken.dtype != np.float64:
        product: F64 = taken * weight
        return product
    taken *= weight
    return taken


def _box_taps(size: int) -> tuple[NDArray[np.int64], F64]:
    """Source indices and weights, both (max(1, size // 2), 3), of the box filter on one axis.

    New pixel k covers [k * f, (k + 1) * f) in source pixels, f = size / new_size (2 for even
    sizes, 2 + 1/new_size for odd ones, 1 for size 1), so it touches at most three source
    pixels from floor(k * f) on; each weighs the length of its overlap with the interval,
    divided by f. Taps past the edge have zero overlap and are clamped to a valid index.
    """
    new_size = max(1, size // 2)
    scale = size / new_size
    start = np.arange(new_size)[:, None] * scale
    first = np.floor(start).astype(np.int64) + np.arange(3)[None, :]
    overlap = np.minimum(first + 1, start + scale) - np.maximum(first, start)
    weight: F64 = np.clip(overlap, 0.0, None) / scale
    return np.minimum(first, size - 1), weight


# --- colour key, premultiplied alpha, power-of-two resize ----------------------------------------
#
# These work on texel values as float64 on the 0..255 scale and do not round, so a chain of them
# rounds once, at the end (`texels`); only the colour key, an exact comparison, works on bytes.


def apply_color_key(rgba: ArrayLike, key: Sequence[int] = (255, 0, 255, 255)) -> U8:
    """`rgba` with every texel equal to `key` in all four channels replaced by transparent black.

    The comparison is exact and includes alpha, as XNA's ColorKeyColor is a whole `Color`:
    with the default key (255, 0, 255, 255), magenta that is not fully opaque stays.

    Args:
        rgba: (..., 4) uint8 texels.
        key: the RGBA colour (four integers 0..255) to replace; XNA's default is Magenta.

    Returns:
        A uint8 copy of `rgba`, keyed texels (0, 0, 0, 0).

    >>> apply_color_key(np.array([[255, 0, 255, 255], [255, 0, 255, 254]], np.uint8)).tolist()
    [[0, 0, 0, 0], [255, 0, 255, 254]]
    """
    texels_in = np.asarray(rgba)
    if texels_in.dtype != np.uint8 or texels_in.shape[-1:] != (4,):
        raise ValueError(f"rgba must be (..., 4) uint8, got {texels_in.shape} {texels_in.dtype}")
    keyed = np.all(texels_in == np.asarray(key, dtype=np.uint8), axis=-1)
    result: U8 = np.where(keyed[..., None], np.uint8(0), texels_in)
    return result


def premultiply_alpha(rgba: ArrayLike) -> F64:
    """Colour channels multiplied by alpha: (r a / 255, g a / 255, b a / 255, a), in float64.

    Returned unrounded on the 0..255 scale. Rounded to bytes (`texels`) from 8-bit input, no
    value ever lies halfway between two bytes (c a / 255 = k + 1/2 would need 2 c a = 255 (2k + 1),
    even = odd), so round-to-nearest has no ties to break.

    Args:
        rgba: (..., 4) texels on the 0..255 scale (uint8 or float).

    Returns:
        (..., 4) float64.
    """
    # In place on one copy: a large texture's float64 texels are not made four times over.
    result: F64 = np.array(_texel_values(rgba), dtype=np.float64, copy=True)
    colour = result[..., :3]
    colour *= result[..., 3:]
    colour /= 255.0
    return result


def next_power_of_two(n: int) -> int:
    """The smallest power of two that is at least `n` (n >= 1).

    >>> [next_power_of_two(n) for n in (1, 2, 3, 300, 512)]
    [1, 2, 4, 512, 512]
    """
    if n < 1:
        raise ValueError(f"a texture side must be at least 1, got {n}")
    return 1 << (n - 1).bit_length()


def resize_to_power_of_two(rgba: ArrayLike) -> F64:
    """A 2D image resized so that width and height are each the next power of two.

    Sides that are already powers of two are left exactly as they are. Other sides only grow
    (300 becomes 512), so this is magnification, done by **bilinear interpolation** between
    texel centres, one axis after the other (columns, then rows), in float64: output texel j
    of n_out samples the input at x = (j + 1/2) n_in / n_out - 1/2, clamped to [0, n_in - 1],
    as (1 - t) in[floor(x)] + t in[floor(x) + 1] with t = x - floor(x). The corners keep
    their values and the image is not shifted by half a texel. This is Pillow's (and most
    tools') BILINEAR for magnification; XNA's processor resamples with D3DX's filter, whose
    exact weights it does not document.

    Args:
        rgba: (h, w, 4) texels on the 0..255 scale (uint8 or float).

    Returns:
        (next_power_of_two(h), next_power_of_two(w), 4) float64, unrounded.

    >>> resize_to_power_of_two(np.array([[[0.0] * 4, [90.0] * 4, [180.0] * 4]]))[0, :, 0].tolist()
    [0.0, 56.25, 123.75, 180.0]
    """
    values = _texel_values(rgba)
    if values.ndim != 3:
        raise ValueError(f"resize_to_power_of_two takes a 2D (h, w, 4) image, got {values.shape}")
    for axis in (1, 0):
        values = _resample_axis(values, axis, next_power_of_two(values.shape[axis]))
    return values


def _resample_axis(values: F64, axis: int, size: int) -> F64:
    """Linear interpolation of `values` along `axis` to `size` samples, texel centres aligned."""
    old = values.shape[axis]
    if size == old:
        return values
    x = np.clip((np.arange(size) + 0.5) * (old / size) - 0.5, 0.0, old - 1)
    first = np.floor(x).astype(np.int64)
    second = np.minimum(first + 1, old - 1)
    shape = [1] * values.ndim
    shape[axis] = size
    t = (x - first).reshape(shape)
    result: F64 = (
        np.take(values, first, axis=axis) * (1.0 - t) + np.take(values, second, axis=axis) * t
    )
    return result


def texels(values: ArrayLike) -> U8:
    """Texel values on the 0..255 scale as bytes: clipped to [0, 255], rounded to nearest
    (numpy's `rint`: exact halves go to the even byte).

    >>> texels([[-3.0, 127.5, 128.5, 300.0]]).tolist()
    [[0, 128, 128, 255]]
    """
    rounded = np.rint(np.asarray(values, dtype=np.float64))  # a new array: clipped in place
    np.clip(rounded, 0, 255, out=rounded)
    result: U8 = rounded.astype(np.uint8)
    return result


def _texel_values(rgba: ArrayLike) -> F64:
    values = np.asarray(rgba, dtype=np.float64)
    if values.shape[-1:] != (4,) or values.size == 0:
        raise ValueError(f"texels must be a non-empty (..., 4) array, got shape {values.shape}")
    return values


# --- normal maps -------------------------------------------------------------------------------


def height_to_normal_map(
    height: ArrayLike,
    strength: float = 1.0,
    green: str = "directx",
    wrap: bool = True,
) -> F64:
    """Tangent-space normals of a height map, from central differences of neighbour texels.

    With h_u = (h[y, x+1] - h[y, x-1]) / 2 and h_v = (h[y+1, x] - h[y-1, x]) / 2 (heights per
    texel; x grows along +u to the right, y along +v down the image, as D3D UVs do), the surface
    z = strength * h(u, v) has the unit normal normalize(-s h_u, -s h_v, 1) in the frame
    (T = +u, B = +v, N). That is the **DirectX** convention: the stored y component lies along
    +v, down the image, which is the direction XNA's binormal (dP/dv) points, so a shader can
    use n = x T + y B + z N with XNA's tangent frames unchanged. The **OpenGL** convention
    stores y along -v (up the image), so its y is the negative.

    Args:
        height: (h, w) float heights, nominally in [0, 1], row 0 the top row.
        strength: scale of the heights relative to a texel's width (bumpiness).
        green: "directx" (y down the image) or "opengl" (y up the image).
        wrap: neighbours wrap around the edges (a tiling texture); otherwise the edges use
            one-sided differences.

    Returns:
        (h, w, 3) float64 unit normals with components in [-1, 1] (z > 0).

    Raises:
        ValueError: for an unknown green convention, a non-2-D or non-finite height map.
    """
    h = np.asarray(height, dtype=np.float64)
    if green not in GREEN_CONVENTIONS:
        raise ValueError(f"green must be 'directx' or 'opengl', got {green!r}")
    if h.ndim != 2 or h.size == 0 or not np.isfinite(h).all():
        raise ValueError(f"height must be a finite, non-empty (h, w) array, got shape {h.shape}")
    dh_dv, dh_du = _neighbour_differences(h, wrap)
    sign_y = -1.0 if green == "directx" else 1.0
    normals = np.stack([-strength * dh_du, sign_y * strength * dh_dv, np.ones_like(h)], axis=-1)
    result: F64 = normals / np.linalg.norm(normals, axis=-1, keepdims=True)
    return result


def _neighbour_differences(h: F64, wrap: bool) -> tuple[F64, F64]:
    """Central differences (d/dy down the rows, d/dx along the columns), heights per texel."""
    if wrap:
        dy = (np.roll(h, -1, axis=0) - np.roll(h, 1, axis=0)) / 2.0
        dx = (np.roll(h, -1, axis=1) - np.roll(h, 1, axis=1)) / 2.0
        return dy, dx
    # np.gradient: central differences inside, one-sided at the edges; zero on a 1-texel axis.
    dy = np.gradient(h, axis=0) if h.shape[0] > 1 else np.zeros_like(h)
    dx = np.gradient(h, axis=1) if h.shape[1] > 1 else np.zeros_like(h)
    return dy, dx


def height_to_offset_map(height: ArrayLike, strength: float = 1.0, wrap: bool = True) -> F64:
    """An offset-vector map of a height map: per texel (b_u, b_v) = (-s h_u, -s h_v), the
    amounts a normal moves along +u (T) and +v (B), with h_u, h_v the central neighbour
    differences of `height_to_normal_map` (so N + b_u T + b_v B is, before normalizing, the
    DirectX normal map's normal). (h, w, 2) float64; `encode_offset_map` stores it."""
    h = np.asarray(height, dtype=np.float64)
    if h.ndim != 2 or h.size == 0 or not np.isfinite(h).all():
        raise ValueError(f"height must be a finite, non-empty (h, w) array, got shape {h.shape}")
    dh_dv, dh_du = _neighbour_differences(h, wrap)
    offsets: F64 = np.stack([-strength * dh_du, -strength * dh_dv], axis=-1)
    return offsets


def encode_offset_map(offsets: ArrayLike) -> U8:
    """Store (b_u, b_v) offsets in [-1, 1] as RGBA8 red and green, (c + 1) * 127.5 rounded,
    like a normal map's x and y; blue 128, alpha 255."""
    b = np.asarray(offsets, dtype=np.float64)
    if b.ndim != 3 or b.shape[2] != 2 or not np.isfinite(b).all():
        raise ValueError(f"offsets must be finite with shape (h, w, 2), got {b.shape}")
    rg = np.rint((np.clip(b, -1.0, 1.0) + 1.0) * 127.5)
    rest = np.broadcast_to([128.0, 255.0], (*b.shape[:2], 2))
    return np.concatenate([rg, rest], axis=-1).astype(np.uint8)


def encode_normal_map(normals: ArrayLike) -> U8:
    """Store unit normals as RGBA8 texels: each component c in [-1, 1] becomes (c + 1) * 127.5.

    Rounded to nearest (127.5 rounds to 128), so the flat normal (0, 0, 1) is (128, 128, 255)
    and a shader's 2 * c - 1 decodes it to within 1/255. Alpha is 255.

    Args:
        normals: (h, w, 3) float, components in [-1, 1] (values outside are clamped).

    Returns:
        (h, w, 4) uint8 RGBA.
    """
    n = np.asarray(normals, dtype=np.float64)
    if n.ndim != 3 or n.shape[2] != 3:
        raise ValueError(f"normals must have shape (h, w, 3), got {n.shape}")
    if not np.isfinite(n).all():
        raise ValueError("normals must be finite")
    rgb = np.rint((np.clip(n, -1.0, 1.0) + 1.0) * 127.5)
    alpha = np.full((*n.shape[:2], 1), 255.0)
    encoded: U8 = np.concatenate([rgb, alpha], axis=-1).astype(np.uint8)
    return encoded
