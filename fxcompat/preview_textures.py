"""The textures the preview rig gives a texture nobody set: the file its SAS `ResourceName`
names beside the effect, the texels of its D3DX texture shader, or a placeholder for its role.

- **Resources**: `texture T < string ResourceName = "brick.dds"; >` (FX Composer, RenderMonkey
  and the SDK also write `Name`, `File` or `FileName`) is loaded when the file lies in the
  effect's folder or below it, matched in any case as Windows does, backslashes read as
  folders; when it is not there but an image of the same name with another suffix is (a
  course's `brick.png` for the `brick.dds` of the original), that is loaded and said. What
  Pillow cannot decode (most .dds files, cube maps) is reported and a placeholder used.
- **Texture shaders**: `texture Noise < string function = "GenerateNoise"; int width = 64;
  int height = 64; >` (or `float2 Dimensions = {64, 64}`, NVIDIA's form) is filled as
  D3DXFillTextureTX fills it: the function is evaluated (by the reference evaluator) at the
  centre of every texel of every mip level, its `POSITION` input the texel's coordinates
  ((x + 0.5) / w, (y + 0.5) / h) for a 2D texture, the three of a volume's texel, or for a
  cube the direction to the texel's centre on its face (unnormalized, face axes as D3D's
  cube maps lay them); its `PSIZE` input, if it has one, the texel's size. A scalar result
  fills all four channels, as a `COLOR` output register replicates it.
- **Placeholders** (generated here, deterministic): a checker over a colour gradient for
  colour maps and anything unnamed, bumps (a tiling height field through
  `height_to_normal_map`, DirectX green) for normal maps, the same height field for height
  maps, the shipped sky cube for cube and environment maps, mid grey for specular or gloss
  maps, a grey ramp for ramps and toon look-ups.

`placeholder` and `resource_file` are pure; `fill_texture_shader` needs the effect's typed
module. The rig (`fxcompat.preview`) decides which applies and reports it.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.assets import asset_path
from fxcompat.content import (
    TextureData,
    TextureProcessorOptions,
    encode_normal_map,
    height_to_normal_map,
    load_cube_texture,
    load_processed_texture,
    make_texture,
    texels,
)
from fxcompat.diagnostics import Code, FxError
from fxcompat.semantics import normalize_semantic
from fxcompat.typecheck import TypedModule
from fxcompat.types import Vector

F64 = npt.NDArray[np.float64]

RESOURCE_KEYS = ("resourcename", "name", "file", "filename")
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tga", ".gif", ".tif", ".tiff", ".dds")
DEFAULT_SHADER_SIZE = 64
# The largest texture-shader texture evaluated, per side (2D and cube; a volume: MAX_VOLUME).
MAX_SHADER_SIDE = 1024
MAX_VOLUME_SIDE = 128
# What each placeholder is called in the notes, by role.
PLACEHOLDER_NAMES = {
    "color": "a placeholder checker",
    "normal": "placeholder bumps",
    "height": "placeholder heights (bumps)",
    "environment": "the sky cube (textures/sky_*.png)",
    "specular": "mid grey",
    "ramp": "a grey ramp",
}
_SKY_FACES = ("sky_px", "sky_nx", "sky_py", "sky_ny", "sky_pz", "sky_nz")
_SIDE = 256  # placeholder side
_CELLS = 8  # checker squares and bumps per side


# ---- placeholders -----------------------------------------------------------------------------


def placeholder(role: str | None, dimension: str) -> tuple[TextureData, str]:
    """The placeholder for a texture of `role` (a `naming.texture_role_of` result, None for
    one its name says nothing of) read as `dimension`, and what the notes call it. Every
    cube sampler gets the sky; a 1D one a ramp or stripes; a volume a 3D checker."""
    if dimension == "CUBE":
        return _sky_cube(), PLACEHOLDER_NAMES["environment"]
    kind = role if role in PLACEHOLDER_NAMES else "color"
    if dimension == "3D":
        return _checker_3d(), "a placeholder 3D checker"
    if dimension == "1D":
        if kind == "ramp":
            return _ramp(1), PLACEHOLDER_NAMES["ramp"]
        return _stripes(), "placeholder stripes"
    return _placeholder_2d(kind), PLACEHOLDER_NAMES[kind]


@cache
def _placeholder_2d(kind: str) -> TextureData:
    if kind == "normal":
        normals = height_to_normal_map(bump_heights(), strength=8.0, green="directx")
        return make_texture(encode_normal_map(normals), name="placeholder bumps")
    if kind == "height":
        return make_texture(_grey(bump_heights()), name="placeholder heights")
    if kind == "environment":  # a 2D environment map (sphere map): the sky ahead
        return make_texture(_sky_cube().levels[0][4], name="sky_pz.png")
    if kind == "specular":
        return make_texture(_grey(np.full((4, 4), 0.5)), name="mid grey")
    if kind == "ramp":
        return _ramp(4)
    return make_texture(_tinted_checker(), name="placeholder checker")


def bump_heights(side: int = _SIDE) -> F64:
    """A tiling height field in [0, 1]: `_CELLS` x `_CELLS` round bumps, (side, side)."""
    u = (np.arange(side) + 0.5) / side
    wave = np.sin(np.pi * _CELLS * u) ** 2
    heights: F64 = np.outer(wave, wave)
    return heights


def _checker(shape: tuple[int, ...]) -> F64:
    """0.8 / 0.35 squares, `_CELLS` along each axis, the first one light."""
    cells = [((np.arange(n) * _CELLS) // n) for n in shape]
    parity = np.zeros(shape, dtype=np.int64)
    for axis, index in enumerate(cells):
        parity = parity + index.reshape([-1 if a == axis else 1 for a in range(len(shape))])
    values: F64 = np.where(parity % 2 == 0, 0.8, 0.35)
    return values


def _tinted_checker() -> npt.NDArray[np.uint8]:
    """The colour placeholder: the checker over a smooth gradient (red rising along u, green
    along v, blue falling along u), opaque. The gradient shows which way the UVs run and
    gives a post-processing effect (a grey-scale, a threshold, a blur) many colours to work
    on; a grey checker would leave it two."""
    u = (np.arange(_SIDE) + 0.5) / _SIDE
    red, green = np.meshgrid(0.25 + 0.75 * u, 0.25 + 0.75 * u)
    tint = np.stack([red, green, 1.0 - 0.75 * red + 0.1875], axis=-1)
    rgb = texels(tint * _checker((_SIDE, _SIDE))[..., None] * 255.0)
    return np.concatenate([rgb, np.full((_SIDE, _SIDE, 1), 255, np.uint8)], axis=-1)


def _grey(values: F64) -> npt.NDArray[np.uint8]:
    """Grey RGBA texels of values in [0, 1], opaque."""
    grey = texels(values * 255.0)
    return np.stack([grey, grey, grey, np.full_like(grey, 255)], axis=-1)


@cache
def _checker_3d() -> TextureData:
    return make_texture(_grey(_checker((32, 32, 32))), "3D", name="placeholder 3D checker")


@cache
def _stripes() -> TextureData:
    return make_texture(_grey(_checker((1, _SIDE))), "1D", name="placeholder stripes")


@cache
def _ramp(height: int) -> TextureData:
    ramp = np.tile((np.arange(_SIDE) + 0.5) / _SIDE, (height, 1))
    return make_texture(_grey(ramp), "1D" if height == 1 else "2D", name="grey ramp")


@cache
def _sky_cube() -> TextureData:
    return load_cube_texture([asset_path("textures", f"{face}.png") for face in _SKY_FACES])


# ---- resources --------------------------------------------------------------------------------


def resource_name(annotations: Mapping[str, Any]) -> str | None:
    """The file a texture's SAS annotations name (`ResourceName`, `Name`, `File`), if any."""
    for key in RESOURCE_KEYS:
        value = annotation(annotations, key)
        if isinstance(value, str) and value.strip():
            return value.strip()
    return None


def resource_file(name: str, folder: Path) -> tuple[Path | None, str]:
    """The file `name` (as an effect writes it: backslashes, any case) means in `folder`, or
    one of the same name with another image suffix, or (a name elsewhere: RenderMonkey's
    `..\\..\\Media\\Textures\\Snow.dds`) its file name beside the effect; None with the
    reason when there is none. Nothing outside `folder` is looked at."""
    parts = [p for p in re.split(r"[\\/]+", name) if p not in ("", ".")]
    if not parts:
        return None, "it names no file"
    outside = bool(re.match(r"^([A-Za-z]:|[\\/])", name)) or ".." in parts
    if not outside:
        directory = _folder(folder, parts[:-1])
        found = _image(directory, parts[-1]) if directory is not None else None
        if found is not None:
            return found
    if len(parts) > 1:  # its file name alone, beside the effect
        found = _image(folder, parts[-1])
        if found is not None:
            return found[0], "its file name, beside the effect"
    where = "outside the effect's folder" if outside else "not beside the effect"
    return None, f"it is {where}, and no {Path(parts[-1]).stem!r} image is beside it"


def _folder(folder: Path, parts: list[str]) -> Path | None:
    for part in parts:
        found = _entry(folder, part, want_dir=True)
        if found is None:
            return None
        folder = found
    return folder


def _image(directory: Path, file_name: str) -> tuple[Path, str] | None:
    """`file_name` in `directory` in any case, else an image of its stem with another suffix
    (a course's brick.png for the original's brick.dds)."""
    exact = _entry(directory, file_name)
    if exact is not None:
        return exact, ""
    stem = Path(file_name).stem.casefold()
    for entry in sorted(directory.iterdir()):
        if entry.is_file() and entry.stem.casefold() == stem:
            if entry.suffix.lower() in IMAGE_SUFFIXES:
                return entry, f"the {entry.suffix} of that name"
    return None


def _entry(directory: Path, part: str, want_dir: bool = False) -> Path | None:
    """`part` in `directory`: its exact spelling first, then any case (as Windows finds it)."""
    exact = directory / part
    if (exact.is_dir() if want_dir else exact.is_file()) and exact.name == part:
        return exact
    folded = part.casefold()
    for entry in sorted(directory.iterdir()):
        if entry.name.casefold() == folded and (entry.is_dir() if want_dir else entry.is_file()):
            return entry
    return None


def load_resource(path: Path, dimension: str, options: TextureProcessorOptions) -> TextureData:
    """The texture of an image file for a sampler of `dimension`, processed with the scene's
    texture options; FxError (E0101) when it cannot be decoded or made that dimension."""
    if dimension in ("CUBE", "3D"):
        kind = "cube" if dimension == "CUBE" else "volume"
        raise FxError.at(
            Code.TEXTURE,
            f"{path.name!r} would be a {kind} texture, which fxcompat reads only from six face "
            "images in a scene's [textures]",
        )
    data = load_processed_texture(path, options)
    if dimension == "1D" and data.height != 1:
        raise FxError.at(
            Code.TEXTURE, f"{path.name!r} is {data.width}x{data.height}, not one row (a 1D texture)"
        )
    return data


# ---- texture shaders --------------------------------------------------------------------------


def shader_function(annotations: Mapping[str, Any]) -> str | None:
    """The function a texture's `string function = "..."` annotation names, if any."""
    value = annotation(annotations, "function")
    return value.strip() if isinstance(value, str) and value.strip() else None


def shader_size(annotations: Mapping[str, Any], dimension: str) -> tuple[tuple[int, ...], str]:
    """The size a texture shader fills: (w, h) for 2D, (w, h, d) for a volume, (s,) for a
    cube, from `width`/`height`/`depth` or `Dimensions`; the default, or a cap, is said."""
    axes = {"2D": 2, "1D": 1, "3D": 3, "CUBE": 1}[dimension]
    given = [annotation(annotations, key) for key in ("width", "height", "depth")][:axes]
    dims = annotation(annotations, "dimensions")
    if isinstance(dims, tuple):
        given = [*dims, None, None][:axes]
    elif isinstance(dims, int | float) and not isinstance(dims, bool):
        given = [dims] * axes
    cap = MAX_VOLUME_SIDE if dimension == "3D" else MAX_SHADER_SIDE
    sizes, said = [], ""
    for value in given:
        if isinstance(value, int | float) and not isinstance(value, bool) and value >= 1:
            sizes.append(min(int(value), cap))
            if value > cap:
                said = f"; at most {cap} texels a side are evaluated"
        else:
            sizes.append(sizes[0] if sizes else DEFAULT_SHADER_SIZE)
            said = said or f"; no size given, so {DEFAULT_SHADER_SIZE} texels a side"
    if dimension == "1D":
        return (sizes[0], 1), said
    return tuple(sizes), said


def fill_texture_shader(
    typed: TypedModule,
    function: str,
    dimension: str,
    size: tuple[int, ...],
    uniforms: Mapping[str, Any],
) -> TextureData:
    """The texture D3DXFillTextureTX makes from `function` for every mip level of a texture of
    `dimension` and level-0 `size`; FxError when the function is missing, has no POSITION
    input, or cannot be evaluated."""
    from fxcompat.reference import evaluate_function

    info = typed.function(function)
    if info is None:
        raise FxError.at(Code.UNKNOWN_ENTRY, f"the effect has no function {function!r}")
    slots = {normalize_semantic(p.semantic): i for i, p in enumerate(info.params) if p.semantic}
    if "POSITION0" not in slots:
        raise FxError.at(
            Code.BAD_SEMANTIC,
            f"texture function {function!r} has no POSITION input (the texel's coordinates)",
        )
    levels = []
    for level_size in _mip_sizes(size, dimension):
        position, texel = _texel_coordinates(level_size, dimension)
        args: list[Any] = [np.zeros((len(position), *_shape(p.type))) for p in info.params]
        args[slots["POSITION0"]] = _fit(position, info.params[slots["POSITION0"]].type)
        if "PSIZE0" in slots:
            args[slots["PSIZE0"]] = _fit(texel, info.params[slots["PSIZE0"]].type)
        with np.errstate(all="ignore"):
            result, _, _ = evaluate_function(typed, function, args, uniforms=dict(uniforms))
        levels.append(_texels(result, len(position), level_size, dimension))
    return TextureData(tuple(levels), f"{function}()", dimension)


def _mip_sizes(size: tuple[int, ...], dimension: str) -> list[tuple[int, ...]]:
    sizes = [size]
    while max(sizes[-1]) > 1:
        sizes.append(tuple(max(1, n // 2) for n in sizes[-1]))
    if dimension == "1D":  # only the width halves
        sizes = [(n[0], 1) for n in sizes]
    return sizes


def _texel_coordinates(size: tuple[int, ...], dimension: str) -> tuple[F64, F64]:
    """Each texel's centre (lanes in the level's memory order: row by row, slice by slice,
    face by face) and the texel's size, as the function's POSITION and PSIZE take them."""
    if dimension == "CUBE":
        side = size[0]
        s = (np.arange(side) + 0.5) / side * 2.0 - 1.0  # -1..1 across the face
        t, u = np.meshgrid(s, s, indexing="ij")  # t down the rows, u along them
        faces = [_face_direction(face, u.ravel(), t.ravel()) for face in range(6)]
        return np.concatenate(faces), np.full((6 * side * side, 3), 2.0 / side)
    axes = [(np.arange(n) + 0.5) / n for n in size]  # x, y[, z]
    grids = np.meshgrid(*axes[::-1], indexing="ij")[::-1]  # memory order: z, y, x outermost
    centres = np.stack([g.ravel() for g in grids], axis=1)
    return centres, np.tile(1.0 / np.asarray(size, dtype=np.float64), (len(centres), 1))


# The direction to a cube face's texel from its coordinates (u along a row, t down the rows,
# both -1..1): the face's major axis, and which axes u and t run along, as D3D lays faces.
_FACE_AXES = (
    (0, 1.0, (2, -1.0), (1, -1.0)),
    (0, -1.0, (2, 1.0), (1, -1.0)),
    (1, 1.0, (0, 1.0), (2, 1.0)),
    (1, -1.0, (0, 1.0), (2, -1.0)),
    (2, 1.0, (0, 1.0), (1, -1.0)),
    (2, -1.0, (0, -1.0), (1, -1.0)),
)


def _face_direction(face: int, u: F64, t: F64) -> F64:
    axis, sign, (u_axis, u_sign), (t_axis, t_sign) = _FACE_AXES[face]
    direction = np.zeros((len(u), 3))
    direction[:, axis] = sign
    direction[:, u_axis] = u_sign * u
    direction[:, t_axis] = t_sign * t
    return direction


def _shape(t: Any) -> tuple[int, ...]:
    return (t.size,) if isinstance(t, Vector) else ()


def _fit(values: F64, t: Any) -> F64:
    """Coordinates in the parameter's width: cut, or padded with zeros."""
    width = t.size if isinstance(t, Vector) else 1
    fitted = np.zeros((len(values), width))
    n = min(width, values.shape[1])
    fitted[:, :n] = values[:, :n]
    return fitted if isinstance(t, Vector) else fitted[:, 0]


def _texels(result: Any, lanes: int, size: tuple[int, ...], dimension: str) -> Any:
    """A function's results as one RGBA8 level: scalars replicated, float2/float3 with the
    rest (0, 1) as D3DX fills a missing channel; clamped to [0, 1]; NaN reads 0."""
    values = np.broadcast_to(np.asarray(result, dtype=np.float64), (lanes, *np.shape(result)[1:]))
    if values.ndim == 1 or values.shape[1] == 1:  # a scalar: the register replicates it
        values = np.repeat(values.reshape(lanes, 1), 4, axis=1)
    elif values.shape[1] < 4:
        rest = np.tile([0.0, 0.0, 1.0][values.shape[1] - 1 :], (lanes, 1))
        values = np.concatenate([values, rest], axis=1)[:, :4]
    rgba = texels(np.nan_to_num(np.clip(values, 0.0, 1.0), nan=0.0) * 255.0)
    if dimension == "CUBE":
        return rgba.reshape(6, size[0], size[0], 4)
    return rgba.reshape(*size[::-1], 4)


# ---- annotations ------------------------------------------------------------------------------


def annotation(annotations: Mapping[str, Any], key: str) -> Any:
    """The value of annotation `key` in any case (SAS hosts read them so), or None."""
    for name, item in annotations.items():
        if name.casefold() == key:
            return item.value
    return None
