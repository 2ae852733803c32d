"""XNA's ModelProcessor and TextureProcessor: their options, with XNA 4.0's defaults, and the
functions that apply them to a `MeshData` and to an image.

The options are frozen dataclasses with snake_case fields; scene files and the command line
name them as XNA does (`GenerateTangentFrames`, `ColorKeyColor`, ...), through
`MODEL_PROCESSOR_PARAMETERS` and `model_parameter`. `process_model` applies the geometry
options (scale, rotations, winding, normals, vertex colours, tangent frames) and
`process_texture` the pixel ones (colour key, premultiplied alpha, power-of-two resize, mip
chain). A value a user gets wrong is an `FxError` (E0300) naming the XNA property.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fxcompat.content.mesh import MeshData, mesh_tangent_frames
from fxcompat.content.tangents import generate_normals
from fxcompat.content.textures import (
    TextureData,
    apply_color_key,
    load_image,
    make_texture,
    premultiply_alpha,
    resize_to_power_of_two,
    texels,
)
from fxcompat.diagnostics import Code, DiagnosticSink, FxError
from fxcompat.records import record
from fxcompat.suggest import closest

RGBA8 = tuple[int, int, int, int]
Matrix = NDArray[np.float64]

MAGENTA: RGBA8 = (255, 0, 255, 255)  # XNA's Color.Magenta, the default ColorKeyColor
# XNA's MaterialProcessorDefaultEffect and TextureProcessorOutputFormat values; fxcompat
# implements the first of each.
XNA_DEFAULT_EFFECTS = (
    "BasicEffect",
    "SkinnedEffect",
    "EnvironmentMapEffect",
    "DualTextureEffect",
    "AlphaTestEffect",
)
XNA_TEXTURE_FORMATS = ("Color", "DxtCompressed", "NoChange")

# ---- checking one value ----------------------------------------------------------------------
#
# Each check returns the value normalized (a tuple for a colour, a float for a number) or raises
# ValueError with the "must be ..." part of the message; callers add where and what was given.


def _check_bool(value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError("must be true or false")
    return value


def _check_color(value: Any) -> RGBA8:
    ok = isinstance(value, list | tuple) and len(value) == 4
    ok = ok and all(isinstance(v, int | np.integer) and not isinstance(v, bool) for v in value)
    if not ok or not all(0 <= v <= 255 for v in value):
        raise ValueError("must be [r, g, b, a], four whole numbers from 0 to 255")
    r, g, b, a = (int(v) for v in value)
    return (r, g, b, a)


def _check_number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value):
        raise ValueError("must be a finite number (degrees)")
    return float(value)


def _check_scale(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value):
        raise ValueError("must be a finite number other than 0")
    if value == 0:
        raise ValueError("must be a finite number other than 0 (0 flattens the model to a point)")
    return float(value)


def _check_effect(value: Any) -> str:
    if value != "BasicEffect":
        known = " (the other XNA default effects are not implemented)"
        raise ValueError(f"must be 'BasicEffect'{known if value in XNA_DEFAULT_EFFECTS else ''}")
    return "BasicEffect"


def _check_tangent_mode(value: Any) -> str:
    if value not in ("xna", "mikktspace"):
        raise ValueError("must be 'xna' (XNA's CalculateTangentFrames) or 'mikktspace'")
    return str(value)


def _check_format(value: Any) -> str:
    if value != "Color":
        reason = "fxcompat keeps textures as 8-bit RGBA and does not DXT-compress them"
        raise ValueError(f"must be 'Color' ({reason})")
    return "Color"


_CHECKS: dict[str, Callable[[Any], Any]] = {
    "bool": _check_bool,
    "color": _check_color,
    "degrees": _check_number,
    "scale": _check_scale,
    "effect": _check_effect,
    "format": _check_format,
    "tangentmode": _check_tangent_mode,
}


# ---- the options -----------------------------------------------------------------------------


@record(frozen=True, slots=True)
class TextureProcessorOptions:
    # XNA 4.0's TextureProcessor properties and defaults: texels equal to color_key_color
    # (RGBA bytes, alpha included) become transparent black when color_key_enabled; colour
    # channels are multiplied by alpha when premultiply_alpha; sides grow to the next power of
    # two when resize_to_power_of_two; the mip chain is built when generate_mipmaps (false for
    # a stand-alone texture; ModelProcessorOptions.texture_options() passes the model's true).
    # texture_format: only "Color" (XNA's TextureProcessor default).
    color_key_color: RGBA8 = MAGENTA
    color_key_enabled: bool = True
    generate_mipmaps: bool = False
    premultiply_alpha: bool = True
    resize_to_power_of_two: bool = False
    texture_format: str = "Color"

    def __post_init__(self) -> None:
        _check_fields(self, "TextureProcessor", TEXTURE_PROCESSOR_PARAMETERS)


@record(frozen=True, slots=True)
class ModelProcessorOptions:
    # XNA 4.0's ModelProcessor properties and defaults (the XNA names are in
    # MODEL_PROCESSOR_PARAMETERS). The texture options go to every texture of the model (see
    # texture_options); rotation_x/y/z are degrees, applied Z, then X, then Y, then the uniform
    # scale (transform()); swap_winding_order reverses every triangle; premultiply_vertex_colors
    # multiplies vertex RGB by A; generate_tangent_frames builds and checks tangent frames at
    # load. Two differences: texture_format is "Color" (XNA's ModelProcessor default is
    # DxtCompressed, which fxcompat does not do), and generate_normals is fxcompat's own
    # (regenerate normals even where the file has them; missing ones are always generated).
    color_key_color: RGBA8 = MAGENTA
    color_key_enabled: bool = True
    default_effect: str = "BasicEffect"
    generate_mipmaps: bool = True
    generate_tangent_frames: bool = False
    premultiply_texture_alpha: bool = True
    premultiply_vertex_colors: bool = True
    resize_textures_to_power_of_two: bool = False
    rotation_x: float = 0.0
    rotation_y: float = 0.0
    rotation_z: float = 0.0
    scale: float = 1.0
    swap_winding_order: bool = False
    texture_format: str = "Color"
    generate_normals: bool = False
    # fxcompat's own, like generate_normals: the frames GenerateTangentFrames builds, XNA's
    # ("xna") or MikkTSpace's ("mikktspace", which splits vertices where handedness differs).
    tangent_frame_mode: str = "xna"

    def __post_init__(self) -> None:
        _check_fields(self, "ModelProcessor", MODEL_PROCESSOR_PARAMETERS)

    def texture_options(self) -> TextureProcessorOptions:
        """The options XNA's ModelProcessor hands on to the textures of its materials."""
        return TextureProcessorOptions(
            color_key_color=self.color_key_color,
            color_key_enabled=self.color_key_enabled,
            generate_mipmaps=self.generate_mipmaps,
            premultiply_alpha=self.premultiply_texture_alpha,
            resize_to_power_of_two=self.resize_textures_to_power_of_two,
            texture_format=self.texture_format,
        )

    def transform(self) -> Matrix:
        """The processor's 4x4 transform, XNA memory order (row vectors, `v * M`):
        `CreateRotationZ(z) * CreateRotationX(x) * CreateRotationY(y) * CreateScale(scale)`,
        the order MonoGame's ModelProcessor (following XNA's) builds it in.

        >>> ModelProcessorOptions(scale=2).transform().diagonal().tolist()
        [2.0, 2.0, 2.0, 1.0]
        """
        x, y, z = np.radians([self.rotation_x, self.rotation_y, self.rotation_z])
        m = _rotation(2, z) @ _rotation(0, x) @ _rotation(1, y)
        return m @ np.diag([self.scale, self.scale, self.scale, 1.0])


def _rotation(axis: int, radians: float) -> Matrix:
    """XNA's `Matrix.CreateRotationX/Y/Z` (axis 0, 1, 2): counter-clockwise looking down the
    axis towards the origin, for row vectors; e.g. CreateRotationX has M23 = sin, M32 = -sin."""
    c, s = np.cos(radians), np.sin(radians)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = np.eye(4)
    m[i, i] = m[j, j] = c
    m[i, j], m[j, i] = s, -s
    return m


# XNA property name -> (field, kind), in the order of XNA's property lists.
_MODEL_TABLE: dict[str, tuple[str, str]] = {
    "ColorKeyColor": ("color_key_color", "color"),
    "ColorKeyEnabled": ("color_key_enabled", "bool"),
    "DefaultEffect": ("default_effect", "effect"),
    "GenerateMipmaps": ("generate_mipmaps", "bool"),
    "GenerateTangentFrames": ("generate_tangent_frames", "bool"),
    "PremultiplyTextureAlpha": ("premultiply_texture_alpha", "bool"),
    "PremultiplyVertexColors": ("premultiply_vertex_colors", "bool"),
    "ResizeTexturesToPowerOfTwo": ("resize_textures_to_power_of_two", "bool"),
    "RotationX": ("rotation_x", "degrees"),
    "RotationY": ("rotation_y", "degrees"),
    "RotationZ": ("rotation_z", "degrees"),
    "Scale": ("scale", "scale"),
    "SwapWindingOrder": ("swap_winding_order", "bool"),
    "TextureFormat": ("texture_format", "format"),
    "GenerateNormals": ("generate_normals", "bool"),
    "TangentFrameMode": ("tangent_frame_mode", "tangentmode"),
}
_TEXTURE_TABLE: dict[str, tuple[str, str]] = {
    "ColorKeyColor": ("color_key_color", "color"),
    "ColorKeyEnabled": ("color_key_enabled", "bool"),
    "GenerateMipmaps": ("generate_mipmaps", "bool"),
    "PremultiplyAlpha": ("premultiply_alpha", "bool"),
    "ResizeToPowerOfTwo": ("resize_to_power_of_two", "bool"),
    "TextureFormat": ("texture_format", "format"),
}
MODEL_PROCESSOR_PARAMETERS = tuple(_MODEL_TABLE)
TEXTURE_PROCESSOR_PARAMETERS = tuple(_TEXTURE_TABLE)

# The names Visual Studio's Properties window shows (the lecture's table, which cuts some
# short), so that a key copied from there is pointed at its property name.
_DISPLAY_NAMES = {
    "Color Key Color": "ColorKeyColor",
    "Color Key Enabled": "ColorKeyEnabled",
    "Default Effect": "DefaultEffect",
    "Generate Mipmap": "GenerateMipmaps",
    "Generate Tangent": "GenerateTangentFrames",
    "Premultiply Texture": "PremultiplyTextureAlpha",
    "Premultiply Vertex": "PremultiplyVertexColors",
    "Resize Textures to": "ResizeTexturesToPowerOfTwo",
    "X Axis Rotation": "RotationX",
    "Y Axis Rotation": "RotationY",
    "Z Axis Rotation": "RotationZ",
    "Swap Winding Order": "SwapWindingOrder",
    "Texture Format": "TextureFormat",
}


def _check_fields(options: Any, processor: str, names: Sequence[str]) -> None:
    """Check and normalize every field of `options` (FxError naming the XNA property)."""
    table = _MODEL_TABLE if processor == "ModelProcessor" else _TEXTURE_TABLE
    for name in names:
        field_name, kind = table[name]
        value = getattr(options, field_name)
        try:
            object.__setattr__(options, field_name, _CHECKS[kind](value))
        except ValueError as exc:
            raise FxError.at(
                Code.OPTION, f"{processor} {name} ({field_name}) {exc}, not {value!r}"
            ) from None


def model_parameter(name: str, value: Any) -> tuple[str, Any]:
    """The `ModelProcessorOptions` field and checked value of XNA property `name`.

    Raises:
        KeyError: if `name` is not a ModelProcessor property (see `suggest_parameter`).
        ValueError: with the "must be ..." part of the message if `value` is wrong.

    >>> model_parameter("RotationX", 90)
    ('rotation_x', 90.0)
    """
    field_name, kind = _MODEL_TABLE[name]
    return field_name, _CHECKS[kind](value)


def parse_model_parameter(name: str, text: str) -> Any:
    """The value of XNA property `name` written as text, MGCB's `/processorParam:` way:
    `true`/`false` (any case), `255,0,255,255`, `90`, `BasicEffect`. It is not checked here.

    Raises:
        KeyError: if `name` is not a ModelProcessor property.
    """
    kind = _MODEL_TABLE[name][1]
    word = text.strip()
    if kind == "bool":
        return {"true": True, "false": False}.get(word.lower(), word)
    if kind == "color":
        parts = [p.strip() for p in word.split(",")]
        return [int(p) if re.fullmatch(r"[+-]?\d+", p) else p for p in parts]
    if kind in ("degrees", "scale"):
        try:
            return float(word)
        except ValueError:
            return word
    return word


def suggest_parameter(name: str) -> str | None:
    """The ModelProcessor property a mistyped, snake_case or Properties-window `name` means.

    >>> [suggest_parameter(n) for n in ("generate_tangent_frames", "Generate Tangent", "Scael")]
    ['GenerateTangentFrames', 'GenerateTangentFrames', 'Scale']
    """
    squashed = {_squash(n): n for n in MODEL_PROCESSOR_PARAMETERS}
    squashed.update({_squash(shown): n for shown, n in _DISPLAY_NAMES.items()})
    key = _squash(name)
    if key in squashed:
        return squashed[key]
    close = closest(key, squashed)
    return squashed[close] if close else None


def _squash(name: str) -> str:
    return re.sub(r"[\s_-]", "", name).lower()


# ---- applying them ---------------------------------------------------------------------------


def process_model(
    mesh: MeshData,
    options: ModelProcessorOptions | None = None,
    *,
    tangent_mode: str = "xna",
    sink: DiagnosticSink | None = None,
) -> MeshData:
    """`mesh` as XNA's ModelProcessor leaves it under `options`, in this order:

    1. **Scale and rotation**: positions (float64) times the 3x3 part of `options.transform()`
       (rotation Z, then X, then Y, then the scale), normals by its inverse transpose,
       renormalized (zero normals stay zero). A negative scale mirrors the model, and the
       winding is reversed with it so the outside stays the front (as MonoGame's
       `MeshHelper.TransformScene` does).
    2. **SwapWindingOrder**: every triangle (a, b, c) becomes (c, b, a), turning the front to
       the other side; normals from the file are kept as they are.
    3. **Normals**: generated (`generate_normals`, from the final winding) where the mesh has
       none, and for every vertex when `generate_normals` is on.
    4. **PremultiplyVertexColors**: RGB times A, in float64 (kept as float32, not rounded to
       8 bits as XNA's `Color` would be).
    5. **GenerateTangentFrames**: the frames are built now and kept in the mesh's `tangents`
       and `binormals`, which TANGENT0 and BINORMAL0 are drawn from: XNA's
       (`tangent_frame_mode = "xna"`, one per vertex), or MikkTSpace's ("mikktspace": the
       vertices it splits are appended and the faces re-indexed). A mesh without texture
       coordinates is an error; vertices with fallback frames are reported to `sink`.

    The result is `mesh` itself when nothing changes.

    Args:
        mesh: the model.
        options: defaults to `ModelProcessorOptions()`.
        tangent_mode: as for `build_vertex_channels`.
        sink: receives the tangent-frame warnings.

    Returns:
        The processed mesh, float32 as `MeshData` stores it, with normals.

    Raises:
        FxError: (E0100) GenerateTangentFrames on a mesh without texture coordinates.
    """
    options = options or ModelProcessorOptions()
    linear = options.transform()[:3, :3]
    unchanged = (
        np.array_equal(linear, np.eye(3))
        and not options.swap_winding_order
        and not options.generate_normals
        and mesh.normals is not None
        and (mesh.colors is None or not options.premultiply_vertex_colors)
    )
    result = mesh if unchanged else _processed(mesh, options, linear)
    if options.generate_tangent_frames:
        mode = options.tangent_frame_mode if tangent_mode == "xna" else tangent_mode
        result = _with_tangent_frames(result, mode, sink)
    return result


def _processed(mesh: MeshData, options: ModelProcessorOptions, linear: Matrix) -> MeshData:
    positions = mesh.positions.astype(np.float64) @ linear
    faces = mesh.faces
    if np.linalg.det(linear) < 0:
        faces = faces[:, ::-1]  # mirrored: keep the outside the front
    if options.swap_winding_order:
        faces = faces[:, ::-1]
    normals: ArrayLike | None = None
    if mesh.normals is not None and not options.generate_normals:
        normals = _unit_rows(mesh.normals.astype(np.float64) @ np.linalg.inv(linear).T)
    else:
        normals = generate_normals(positions, faces)
    colors = mesh.colors
    if colors is not None and options.premultiply_vertex_colors:
        wide = colors.astype(np.float64)
        colors = np.concatenate([wide[:, :3] * wide[:, 3:], wide[:, 3:]], axis=1)
    turned = {name: _turned(values, linear) for name, values in _frame_fields(mesh).items()}
    channels = {
        name: _turned(values, linear, name.rstrip("0123456789"))
        for name, values in mesh.channels.items()
    }
    return MeshData(
        positions, faces, normals, mesh.uvs, colors, mesh.name, turned.get("tangents"),
        turned.get("binormals"), channels, mesh.primitive,
    )  # fmt: skip


def _frame_fields(mesh: MeshData) -> dict[str, NDArray[np.float32]]:
    return {
        name: values
        for name in ("tangents", "binormals")
        if (values := getattr(mesh, name)) is not None
    }


def _turned(
    values: NDArray[np.float32], linear: Matrix, usage: str = "TANGENT"
) -> NDArray[np.float64]:
    """A channel under the processor's scale and rotation: positions and tangent-frame
    directions by `linear`, normals by its inverse transpose (renormalized, as NORMAL0 is);
    any other channel (UVs, colours, weights, sizes) as it is."""
    wide = values.astype(np.float64)
    if wide.shape[1] < 3 or usage not in ("POSITION", "NORMAL", "TANGENT", "BINORMAL"):
        return wide
    if usage == "NORMAL":
        wide[:, :3] = _unit_rows(wide[:, :3] @ np.linalg.inv(linear).T)
    else:
        wide[:, :3] = wide[:, :3] @ linear
    return wide


def _unit_rows(rows: NDArray[np.float64]) -> NDArray[np.float64]:
    length = np.linalg.norm(rows, axis=1, keepdims=True)
    result: NDArray[np.float64] = np.divide(rows, length, out=np.zeros_like(rows), where=length > 0)
    return result


def _with_tangent_frames(mesh: MeshData, mode: str, sink: DiagnosticSink | None) -> MeshData:
    """`mesh` carrying its tangent frames (TANGENT0/BINORMAL0 are drawn from them): XNA's,
    one per vertex, or MikkTSpace's, with the vertices it splits appended and the faces
    re-indexed to them."""
    if mesh.uvs is None:
        raise FxError.at(
            Code.CONTENT,
            f"GenerateTangentFrames is on, but mesh {mesh.name!r} has no texture coordinates: "
            "tangent frames are built from them (turn the option off, or give the model UVs)",
        )
    frames = mesh_tangent_frames(mesh, mode, sink)
    source = frames.source
    colors = mesh.colors[source] if mesh.colors is not None else None
    return MeshData(
        mesh.positions[source],
        frames.faces,
        frames.normals,
        mesh.uvs[source],
        colors,
        mesh.name,
        tangents=frames.tangents,
        binormals=frames.binormals,
        channels={name: values[source] for name, values in mesh.channels.items()},
        primitive=mesh.primitive,
    )


def process_texture(
    rgba: ArrayLike, options: TextureProcessorOptions | None = None, *, name: str = "texture"
) -> TextureData:
    """A 2D texture from image pixels as XNA's TextureProcessor makes it under `options`.

    In this order: the colour key (`apply_color_key`: texels equal to ColorKeyColor in all four
    bytes become (0, 0, 0, 0)); premultiplied alpha (`premultiply_alpha`); the resize to
    power-of-two sides (`resize_to_power_of_two`, bilinear magnification). Premultiplying
    before resizing makes the resize filter premultiplied colours, so transparent texels add
    no colour fringe. Those steps run in float64 and level 0 is rounded once at the end
    (`texels`: to nearest, exact halves to even; premultiplication alone never makes halves).
    The mip chain, if asked for, is then box-filtered from level 0 (`generate_mipmaps`).

    Args:
        rgba: (h, w, 4) uint8 RGBA, row 0 the top row.
        options: defaults to `TextureProcessorOptions()`.
        name: what messages call the texture.

    Returns:
        The 2D texture.

    >>> process_texture(np.full((3, 5, 4), 128, np.uint8)).levels[0][0, 0].tolist()
    [64, 64, 64, 128]
    """
    options = options or TextureProcessorOptions()
    pixels = np.asarray(rgba)
    if pixels.dtype != np.uint8 or pixels.ndim != 3 or pixels.shape[2] != 4 or not pixels.size:
        raise ValueError(f"rgba must be (h, w, 4) uint8, got {pixels.shape} {pixels.dtype}")
    if options.color_key_enabled:
        pixels = apply_color_key(pixels, options.color_key_color)
    values = pixels.astype(np.float64)
    if options.premultiply_alpha:
        values = premultiply_alpha(values)
    if options.resize_to_power_of_two:
        values = resize_to_power_of_two(values)
    level0 = texels(values)
    del values  # the float64 texels are dropped before the mip chain makes its own
    return make_texture(level0, "2D", generate_mipmaps=options.generate_mipmaps, name=name)


def load_processed_texture(
    path: str | PathLike[str], options: TextureProcessorOptions | None = None
) -> TextureData:
    """`process_texture` of an image file (see `load_texture` for what is read), named after it.

    Raises:
        FxError: (E0101) if the file is missing or is not a readable image.
    """
    return process_texture(load_image(path), options, name=Path(path).name)
