"""Scene files: the `Scene` record and reading it from TOML (and parameter values from JSON).

A `Scene` is an effect (technique, defines, include directories and root; BasicEffect when
none is named), the output (size, format, clear colour, alpha), a camera (or none: the models
are then in clip space), models with world transforms, parameter values, texture files and XNA's
ModelProcessor options for its content. `load_scene` reads one from TOML and checks
every key and value, so each mistake is an `FxError` located in the scene file (the line and
column of the key, or where `tomllib` stopped), never a silent default; `load_parameter_file`
reads `--params` JSON the same way. Drawing a scene is `fxcompat.scene`'s. The format itself is
described in docs/scenes.md.
"""

from __future__ import annotations

import json
import os
import re
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import field
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.assets import asset_path
from fxcompat.content.importers import MAX_MODEL_BYTES
from fxcompat.content.processors import (
    MODEL_PROCESSOR_PARAMETERS,
    ModelProcessorOptions,
    model_parameter,
    suggest_parameter,
)
from fxcompat.content.textures import MAX_TEXTURE_BYTES
from fxcompat.data_bounds import FLOAT_MAX, check_text, describe_number, out_of_range
from fxcompat.diagnostics import Code, FxError
from fxcompat.effect import value_shape
from fxcompat.files import InputFileError, check_input, read_input
from fxcompat.includes import inside
from fxcompat.png import DEFAULT_PNG_COMPRESSION, PNG_COMPRESSION_LEVELS
from fxcompat.preprocess import MAX_FILE_BYTES
from fxcompat.records import record
from fxcompat.runtime import CORNFLOWER_BLUE, EffectParameter, xna
from fxcompat.scene_paths import ScenePaths
from fxcompat.source import SourceFile, Span, split_lines
from fxcompat.suggest import did_you_mean
from fxcompat.toml_keys import Key, KeyLocator
from fxcompat.types import Sampler, Texture, kind_of

Matrix = npt.NDArray[np.float64]
Vec3 = tuple[float, float, float]
RGBA = tuple[float, float, float, float]

BUILTIN_MODELS = ("sphere", "torus", "quad", "grid", "particles")
# How a model is drawn: its triangles; its vertices as a point list; or as a point list with
# the device's PointSpriteEnable on, as XNA's particle systems set it in C# (a pass that sets
# PointSpriteEnable itself decides). The particle cloud has no triangles.
PRIMITIVES = ("triangles", "points", "point_sprites")
FORMATS = ("png", "npy")
MAX_SIDE = 16384
MAX_SCENE_BYTES = 1 << 20  # a scene file; a course's are a few KiB
MAX_PARAMETER_BYTES = 16 << 20  # a --params JSON file; room for large arrays of values
# What a scene may name, by the code of its error: the readers' byte limits, checked up front.
_FILE_LIMITS = {
    Code.INCLUDE_NOT_FOUND: (MAX_FILE_BYTES, "an effect or include file"),
    Code.CONTENT: (MAX_MODEL_BYTES, "a model file"),
    Code.TEXTURE: (MAX_TEXTURE_BYTES, "a texture file"),
}
DEFAULT_EYE: Vec3 = (0.0, 0.0, 3.0)
# The effect of a scene that names none: XNA's DefaultEffect, fxcompat's own BasicEffect.
BASIC_EFFECT = asset_path("effects", "BasicEffect.fx")

# ---- the scene --------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Camera:
    # XNA's CreateLookAt(position, target, up) and CreatePerspectiveFieldOfView(fov_degrees in
    # radians, the target's width / height, near, far). The defaults are `render`'s camera: a
    # model at the origin seen from (0, 0, 3), y up, 45 degrees.
    position: Vec3 = DEFAULT_EYE
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov_degrees: float = 45.0
    near: float = 0.1
    far: float = 100.0

    def view(self) -> Matrix:
        return xna.create_look_at(self.position, self.target, self.up)

    def projection(self, size: tuple[int, int]) -> Matrix:
        fov = np.radians(self.fov_degrees)
        return xna.create_perspective_field_of_view(fov, size[0] / size[1], self.near, self.far)


@record(frozen=True, slots=True, eq=False)
class Model:
    # source: one of BUILTIN_MODELS or a model file; world: its World matrix (4x4, XNA
    # memory order); span: where the scene names it, for messages (None for --model);
    # primitive: one of PRIMITIVES, None for the model's own (point sprites for the particle
    # cloud, triangles for the rest).
    source: str | Path
    world: Matrix = field(default_factory=xna.identity)
    span: Span | None = None
    primitive: str | None = None

    @property
    def drawn_as(self) -> str:
        """The primitive the model is drawn as (one of PRIMITIVES)."""
        if self.primitive is not None:
            return self.primitive
        return "point_sprites" if self.source == "particles" else "triangles"


@record(frozen=True, slots=True, eq=False)
class Value:
    # A parameter value as given: float64 numbers shaped as written (() one number or bool, (n,)
    # a list, (rows, cols) a list of rows); span: where it was given (None for --set).
    name: str
    numbers: npt.NDArray[np.float64]
    span: Span | None = None


@record(frozen=True, slots=True)
class TextureFile:
    # Texture parameter `name` is loaded from image `path`, or for a cube texture from the six
    # `faces` (+X, -X, +Y, -Y, +Z, -Z; `path` is then the first); span as for Value.
    name: str
    path: Path
    span: Span | None = None
    faces: tuple[Path, ...] = ()


@record(frozen=True, slots=True, eq=False)
class Scene:
    # Everything one render needs. format None: chosen from the output file's suffix; camera
    # None: World, View and Projection start at identity, so positions are clip space (what
    # the quad model wants); processor: how models and textures are processed (XNA's
    # ModelProcessor options); spans: where the top-level keys are ("effect", "technique");
    # strict: no preview rig (fxcompat.preview): what is not given stays zero / black.
    effect: Path
    models: tuple[Model, ...]
    technique: str | None = None
    defines: Mapping[str, str] = field(default_factory=dict)
    include_dirs: tuple[Path, ...] = ()
    include_root: Path | None = None  # None: the rule of fxcompat.includes.find_include_root
    size: tuple[int, int] = (512, 512)
    format: str | None = None
    clear: RGBA = CORNFLOWER_BLUE
    keep_alpha: bool = False
    samples: int = 0  # multisampled antialiasing: samples per pixel (0: none)
    renderer: str = "gl"  # one of RENDERERS
    png_compression: int = DEFAULT_PNG_COMPRESSION  # zlib level 0-9 of a PNG output
    camera: Camera | None = field(default_factory=Camera)
    values: tuple[Value, ...] = ()
    textures: tuple[TextureFile, ...] = ()
    processor: ModelProcessorOptions = field(default_factory=ModelProcessorOptions)
    spans: Mapping[str, Span] = field(default_factory=dict)
    strict: bool = False


def one_model_scene(effect: Path | None, model: str | Path, **fields: Any) -> Scene:
    """The scene of `fxcompat render [EFFECT] --model M ...`: the one model at the origin, seen
    by the default camera (none for the quad, which is in clip space), drawn with `effect`, or
    BasicEffect when it is None; `fields` are the other `Scene` fields (technique, values...)."""
    camera = None if model == "quad" else Camera()
    chosen = BASIC_EFFECT if effect is None else effect
    return Scene(effect=chosen, models=(Model(model),), camera=camera, **fields)


def compose_world(
    scale: Sequence[float], rotation_degrees: Sequence[float], translation: Sequence[float]
) -> Matrix:
    """XNA's `CreateScale(s) * CreateRotationX(a) * CreateRotationY(b) * CreateRotationZ(c) *
    CreateTranslation(t)`: scaled, then turned about x, y and z (in that order), then moved.

    >>> compose_world((2, 2, 2), (0, 0, 0), (1, 0, 0))[3].tolist()
    [1.0, 0.0, 0.0, 1.0]
    """
    a, b, c = np.radians(rotation_degrees)
    m = np.diag([*map(float, scale), 1.0])
    m = m @ xna.create_rotation_x(a) @ xna.create_rotation_y(b) @ xna.create_rotation_z(c)
    m[3, :3] += translation
    return m


# ---- reading a scene file ---------------------------------------------------------------------

# The keys each table allows, in the order messages list them.
_TOP_KEYS = tuple(
    "effect technique defines include_dirs include_root strict output camera model parameters "
    "textures processor".split()
)
_OUTPUT_KEYS = ("size", "format", "clear", "keep_alpha", "samples", "renderer", "png_compression")
RENDERERS = ("gl", "reference")  # the OpenGL runtime, or fxcompat.reference (numpy, no GL)
SAMPLE_COUNTS = (0, 1, 2, 4, 8, 16)  # multisampling: 0 or 1 is none
_CAMERA_KEYS = ("position", "target", "up", "fov_degrees", "near", "far")
_MODEL_KEYS = ("path", "translation", "rotation_degrees", "scale", "world", "primitive")
_TOML_AT = re.compile(r"\s*\(at line (\d+), column (\d+)\)\s*$")
_VALUE_HELP = "a number, true/false, a list of numbers, or a list of rows for a matrix"


def load_scene(
    path: str | PathLike[str],
    *,
    folder: str | PathLike[str] | None = None,
    allow_outside: Sequence[str | PathLike[str]] = (),
) -> Scene:
    """Read and check the TOML scene file at `path` (see docs/scenes.md).

    Paths in the file are relative to the file's directory; files and directories it names
    must exist, and lie inside the scene's root or an `allow_outside` folder
    (`fxcompat.scene_paths`; `folder` is the folder a batch was given). Which parameters exist
    is only known to the effect, so a value for an unknown parameter is reported by
    `bind_effect`, at the value's line.

    Raises:
        FxError: for unreadable or invalid TOML, an unknown key, a value of the wrong type or
            range, or a missing file, located in the scene file where it can be.
    """
    file = Path(path)
    paths = ScenePaths.of(file, folder, allow_outside)
    source = _read_source(file, "scene", MAX_SCENE_BYTES)
    check_text(source, "TOML", "scene")  # nesting and digits the parser would fail on
    try:
        data = tomllib.loads(source.text)
    except tomllib.TOMLDecodeError as exc:
        raise _toml_error(source, str(exc)) from None
    return _SceneReader(source, file.parent, paths).scene(data)


def _read_source(file: Path, what: str, limit: int) -> SourceFile:
    """The text of a scene or parameter file: only a regular file of at most `limit` bytes,
    never waiting on a FIFO (`fxcompat.files.read_input`), and UTF-8."""
    try:
        data = read_input(file, limit, f"a {what}" if what.endswith("file") else f"a {what} file")
        # utf-8-sig: a BOM (Windows editors write one) is dropped, as in an effect file.
        text = data.decode("utf-8-sig").replace("\r\n", "\n").replace("\r", "\n")  # as read_text
        return SourceFile(str(file), text)
    except FileNotFoundError:
        reason = "no such file"
    except UnicodeDecodeError:
        reason = "it is not UTF-8 text"
    except (OSError, ValueError) as exc:  # ValueError: a NUL in the path
        reason = getattr(exc, "strerror", None) or str(exc)
    raise FxError.at(Code.OPTION, f"cannot read {what} {str(file)!r}: {reason}")


def _toml_error(source: SourceFile, message: str) -> FxError:
    """tomllib's "Reason (at line L, column C)" as a located error."""
    lines = split_lines(source.text) or [""]
    line, col = len(lines), len(lines[-1]) + 1  # "(at end of document)"
    match = _TOML_AT.search(message)
    if match:
        line, col = int(match.group(1)), int(match.group(2))
    reason = _TOML_AT.sub("", message).replace("(at end of document)", "").strip()
    reason = f"{reason[:1].lower()}{reason[1:]}" if reason else "it cannot be read"
    return FxError.at(
        Code.OPTION, f"the scene is not valid TOML: {reason}", Span.point(source, line, col)
    )


class _SceneReader:
    """Turns a decoded scene table into a `Scene`, checking each key and value on the way."""

    def __init__(self, source: SourceFile, base: Path, paths: ScenePaths):
        self.source = source
        self.base = base
        self.paths = paths
        self.locator = KeyLocator(source.text)

    def span(self, path: Key) -> Span:
        line, col, width = self.locator.find(path)
        return Span(self.source.name, line, col, line, col + width, self.source)

    def error(self, path: Key, message: str, code: Code = Code.OPTION) -> FxError:
        return FxError.at(code, message, self.span(path))

    def scene(self, data: dict[str, Any]) -> Scene:
        self.table(data, (), _TOP_KEYS)
        models = self.models(data.get("model"))
        all_quads = all(m.source == "quad" for m in models)
        no_camera = None if all_quads else Camera()
        effect = BASIC_EFFECT  # XNA's DefaultEffect: a model that names no effect gets BasicEffect
        if "effect" in data:
            effect = self.file(data["effect"], ("effect",), Code.INCLUDE_NOT_FOUND)
        return Scene(
            effect=effect,
            models=models,
            technique=self.string(data["technique"], ("technique",))
            if "technique" in data
            else None,
            defines=self.defines(data.get("defines", {})),
            include_dirs=self.include_dirs(data.get("include_dirs", [])),
            include_root=self.include_root(data["include_root"], effect)
            if "include_root" in data
            else None,
            camera=self.camera(data["camera"]) if "camera" in data else no_camera,
            values=self.values(data.get("parameters", {})),
            textures=self.textures(data.get("textures", {})),
            processor=self.processor(data.get("processor", {})),
            spans=self.spans(data),
            strict=self.flag(data["strict"], ("strict",)) if "strict" in data else False,
            **self.output(data.get("output", {})),
        )

    def spans(self, data: dict[str, Any]) -> dict[str, Span]:
        """Where the keys later messages point at are: effect, technique, [output] size and
        samples (a render too large for the driver is located at the size)."""
        spans: dict[str, Span] = {}
        for key in ("effect", "technique"):
            if key in data:
                spans[key] = self.span((key,))
        output = data.get("output")
        for key in ("size", "samples"):
            if isinstance(output, dict) and key in output:
                spans[key] = self.span(("output", key))
        return spans

    # -- tables

    def table(self, value: Any, path: Key, allowed: Sequence[str]) -> dict[str, Any]:
        """`value` as a table whose keys are all `allowed`."""
        if not isinstance(value, dict):
            keys = ", ".join(allowed)
            raise self.error(
                path, f"{_label(path)} must be a table (of {keys}), not {_show(value)}"
            )
        for key in value:
            if key not in allowed:
                raise self.error((*path, key), _unknown_key(key, path, allowed))
        return value

    def mapping(self, value: Any, path: Key) -> dict[str, Any]:
        """`value` as a table of any names (parameters, textures, defines)."""
        if not isinstance(value, dict):
            raise self.error(path, f"{_label(path)} must be a table of Name = value entries")
        return value

    def output(self, value: Any) -> dict[str, Any]:
        """The [output] keys given, as Scene fields."""
        read: dict[str, Any] = {
            "size": self.size,
            "format": lambda v, path: self.choice(v, path, FORMATS),
            "clear": lambda v, path: self.numbers(v, path, 4),
            "keep_alpha": self.flag,
            "samples": self.samples,
            "renderer": lambda v, path: self.choice(v, path, RENDERERS),
            "png_compression": self.png_compression,
        }
        table = self.table(value, ("output",), _OUTPUT_KEYS)
        return {key: read[key](v, ("output", key)) for key, v in table.items()}

    def camera(self, value: Any) -> Camera:
        table = self.table(value, ("camera",), _CAMERA_KEYS)
        d = Camera()

        def vector(key: str, default: Vec3) -> Vec3:
            if key not in table:
                return default
            x, y, z = self.numbers(table[key], ("camera", key), 3)
            return (x, y, z)

        def scalar(key: str, default: float) -> float:
            return self.number(table[key], ("camera", key)) if key in table else default

        camera = Camera(
            vector("position", d.position),
            vector("target", d.target),
            vector("up", d.up),
            scalar("fov_degrees", d.fov_degrees),
            scalar("near", d.near),
            scalar("far", d.far),
        )
        self.check_camera(camera)
        return camera

    def check_camera(self, camera: Camera) -> None:
        if not 0 < camera.fov_degrees < 180:
            raise self.error(("camera", "fov_degrees"), "[camera] fov_degrees must be in (0, 180)")
        if not camera.near > 0:
            raise self.error(("camera", "near"), "[camera] near must be greater than 0")
        if not camera.far > camera.near:
            raise self.error(("camera", "far"), "[camera] far must be greater than near")
        direction = np.subtract(camera.position, camera.target)
        if not np.linalg.norm(direction) > 0:
            raise self.error(("camera", "target"), "[camera] target must differ from position")
        if not np.linalg.norm(np.cross(camera.up, direction)) > 1e-9 * np.linalg.norm(direction):
            raise self.error(
                ("camera", "up"), "[camera] up must not be zero or point along the view direction"
            )

    def models(self, value: Any) -> tuple[Model, ...]:
        if value is None:
            raise self.error((), 'the scene has no model: add a [[model]] with path = "sphere"')
        if not isinstance(value, list) or not value:
            raise self.error(
                ("model",), "'model' must be an array of tables, one [[model]] per model"
            )
        return tuple(self.model(entry, ("model", i)) for i, entry in enumerate(value))

    def model(self, value: Any, path: Key) -> Model:
        table = self.table(value, path, _MODEL_KEYS)
        if "path" not in table:
            raise self.error(
                path,
                f"{_label(path)} has no 'path' (a model file, or sphere, torus, quad, grid, "
                "particles)",
            )
        where = (*path, "path")
        name = self.string(table["path"], where)
        source = name if name in BUILTIN_MODELS else self.file(name, where, Code.CONTENT)
        primitive = None
        if "primitive" in table:
            primitive = self.choice(table["primitive"], (*path, "primitive"), PRIMITIVES)
            if source == "particles" and primitive == "triangles":
                raise self.error(
                    (*path, "primitive"),
                    f"{_label(path)}: the particles model is a point list; it has no triangles "
                    '(primitive = "points" or "point_sprites")',
                )
        return Model(source, self.world(table, path), self.span(where), primitive)

    def world(self, table: dict[str, Any], path: Key) -> Matrix:
        parts = [key for key in ("translation", "rotation_degrees", "scale") if key in table]
        if "world" in table:
            if parts:
                raise self.error(
                    (*path, parts[0]),
                    f"{_label(path)} has both 'world' and {parts[0]!r}: give a world matrix, "
                    "or translation / rotation_degrees / scale, not both",
                )
            return self.rows(table["world"], (*path, "world"))
        scale = table.get("scale", 1.0)
        if isinstance(scale, list):
            scale3 = self.numbers(scale, (*path, "scale"), 3)
        else:
            scale3 = (self.number(scale, (*path, "scale")),) * 3
        turn = self.numbers(
            table.get("rotation_degrees", [0, 0, 0]), (*path, "rotation_degrees"), 3
        )
        move = self.numbers(table.get("translation", [0, 0, 0]), (*path, "translation"), 3)
        return compose_world(scale3, turn, move)

    def values(self, value: Any) -> tuple[Value, ...]:
        values = []
        for name, raw in self.mapping(value, ("parameters",)).items():
            too_big = out_of_range(raw)
            if too_big is not None:
                message = f"[parameters] {name}: {_out_of_range(too_big)}"
                raise self.error(("parameters", name), message)
            numbers = numeric_value(raw)
            if numbers is None:
                hint = "; a texture's image goes in [textures]" if isinstance(raw, str) else ""
                message = f"[parameters] {name} must be {_VALUE_HELP}, not {_show(raw)}{hint}"
                raise self.error(("parameters", name), message)
            values.append(Value(name, numbers, self.span(("parameters", name))))
        return tuple(values)

    def textures(self, value: Any) -> tuple[TextureFile, ...]:
        return tuple(
            self.texture(name, raw) for name, raw in self.mapping(value, ("textures",)).items()
        )

    def texture(self, name: str, raw: Any) -> TextureFile:
        """`Name = "file.png"`, or a list of six files for a cube texture."""
        path: Key = ("textures", name)
        if not isinstance(raw, list):
            return TextureFile(name, self.file(raw, path, Code.TEXTURE), self.span(path))
        if len(raw) != 6:
            raise self.error(path, f"{_label(path)}: a cube texture is a list of 6 face images "
                             f"(+X, -X, +Y, -Y, +Z, -Z), not {len(raw)}", Code.TEXTURE)  # fmt: skip
        faces = tuple(self.file(face, path, Code.TEXTURE) for face in raw)
        return TextureFile(name, faces[0], self.span(path), faces)

    def processor(self, value: Any) -> ModelProcessorOptions:
        """[processor]: XNA's ModelProcessor properties by their XNA names."""
        path: Key = ("processor",)
        if not isinstance(value, dict):
            raise self.error(
                path,
                f"[processor] must be a table of XNA ModelProcessor properties, "
                f"e.g. GenerateTangentFrames = true, not {_show(value)}",
            )
        changes = {}
        for name, raw in value.items():
            where = (*path, name)
            try:
                field_name, checked = model_parameter(name, raw)
            except KeyError:
                raise self.error(where, _unknown_processor_key(name)) from None
            except ValueError as exc:
                raise self.error(where, f"{_label(where)} {exc}, not {_show(raw)}") from None
            changes[field_name] = checked
        return ModelProcessorOptions(**changes)

    def defines(self, value: Any) -> dict[str, str]:
        defines = {}
        for name, raw in self.mapping(value, ("defines",)).items():
            if isinstance(raw, bool) or not isinstance(raw, str | int | float):
                raise self.error(
                    ("defines", name),
                    f"[defines] {name} must be a string or a number, not {_show(raw)}",
                )
            defines[name] = str(raw)
        return defines

    def include_dirs(self, value: Any) -> tuple[Path, ...]:
        path: Key = ("include_dirs",)
        if not isinstance(value, list):
            raise self.error(
                path, f"'include_dirs' must be a list of directories, not {_show(value)}"
            )
        directories = tuple(self.base / self.confined(item, path) for item in value)
        for directory in directories:
            if not directory.is_dir():
                raise self.error(path, f"'include_dirs': no such directory {str(directory)!r}")
        return directories

    def include_root(self, value: Any, effect: Path) -> Path:
        """The folder the effect's includes are confined to: it must hold the effect."""
        path: Key = ("include_root",)
        root = self.base / self.confined(value, path)
        if not root.is_dir():
            raise self.error(path, f"'include_root': no such directory {str(root)!r}")
        if not inside(os.path.realpath(effect), os.path.realpath(root)):
            raise self.error(
                path,
                f"'include_root' {str(root)!r} does not contain the effect {str(effect)!r}; "
                "give a folder the effect lies in",
            )
        return root

    # -- values

    def string(self, value: Any, path: Key) -> str:
        if not isinstance(value, str):
            raise self.error(path, f"{_label(path)} must be a string, not {_show(value)}")
        return value

    def confined(self, value: Any, path: Key, code: Code = Code.OPTION) -> str:
        """`value`, a path string, if the scene may read there (`ScenePaths.problem`)."""
        written = self.string(value, path)
        problem = self.paths.problem(self.base, written)
        if problem is not None:
            raise self.error(path, f"{_label(path)}: {_show(written)}: {problem}", code)
        return written

    def file(self, value: Any, path: Key, code: Code) -> Path:
        file = self.base / self.confined(value, path, code)
        limit, what = _FILE_LIMITS[code]
        try:  # a FIFO or /dev/zero named here would hang or flood whatever reads it later
            check_input(file, limit, what)
        except InputFileError as exc:
            message = f"{_label(path)}: cannot read {str(file)!r}: {exc.strerror}"
            raise self.error(path, message, code) from None
        except (OSError, ValueError):  # not there (or unreachable, or a NUL in the name)
            relative = "" if file.is_absolute() else " (relative to the scene's directory)"
            message = f"{_label(path)}: no such file {str(file)!r}{relative}"
            raise self.error(path, message, code) from None
        return file

    def choice(self, value: Any, path: Key, choices: Sequence[str]) -> str:
        if value not in choices:
            wanted = " or ".join(repr(c) for c in choices)
            raise self.error(path, f"{_label(path)} must be {wanted}, not {_show(value)}")
        return str(value)

    def flag(self, value: Any, path: Key) -> bool:
        if not isinstance(value, bool):
            raise self.error(path, f"{_label(path)} must be true or false, not {_show(value)}")
        return value

    def number(self, value: Any, path: Key) -> float:
        number = isinstance(value, int | float) and not isinstance(value, bool)
        if not number or out_of_range(value) is not None:
            message = f"{_label(path)} must be a finite number (at most {FLOAT_MAX:.3g}), "
            raise self.error(path, f"{message}not {_show(value)}")
        return float(value)

    def numbers(self, value: Any, path: Key, count: int) -> tuple[float, ...]:
        numbers = numeric_value(value)
        if numbers is None or numbers.shape != (count,) or any(isinstance(v, bool) for v in value):
            raise self.error(
                path, f"{_label(path)} must be a list of {count} numbers, not {_show(value)}"
            )
        return tuple(float(v) for v in numbers)

    def samples(self, value: Any, path: Key) -> int:
        if isinstance(value, bool) or value not in SAMPLE_COUNTS:
            counts = ", ".join(map(str, SAMPLE_COUNTS))
            raise self.error(path, f"{_label(path)} must be one of {counts}, not {_show(value)}")
        return int(value)

    def png_compression(self, value: Any, path: Key) -> int:
        whole = isinstance(value, int) and not isinstance(value, bool)
        if not whole or value not in PNG_COMPRESSION_LEVELS:
            raise self.error(
                path,
                f"{_label(path)} must be a whole number 0-9 (0: no compression, 9: the "
                f"smallest file), not {_show(value)}",
            )
        return int(value)

    def size(self, value: Any, path: Key) -> tuple[int, int]:
        ok = isinstance(value, list) and len(value) == 2
        ok = ok and all(isinstance(v, int) and not isinstance(v, bool) for v in value)
        if not ok or not all(0 < v <= MAX_SIDE for v in value):
            raise self.error(
                path,
                f"{_label(path)} must be [width, height] in whole pixels, 1..{MAX_SIDE}, "
                f"not {_show(value)}",
            )
        return value[0], value[1]

    def rows(self, value: Any, path: Key) -> Matrix:
        numbers = numeric_value(value)
        if numbers is None or numbers.shape != (4, 4):
            raise self.error(
                path,
                f"{_label(path)} must be a 4x4 matrix, a list of 4 rows of 4 numbers, "
                f"not {_show(value)}",
            )
        return numbers


def _label(path: Key) -> str:
    """How messages name a key: "'effect'", "[output] size", "[[model]] #2 scale"."""
    if not path:
        return "the scene"
    head, *rest = path
    if head == "model":
        table = "[[model]]" + (f" #{int(rest.pop(0)) + 1}" if rest else "")
    elif rest:
        table = f"[{head}]"
    else:
        return repr(head)
    return " ".join([table, *map(str, rest)])


def _unknown_key(key: str, path: Key, allowed: Sequence[str]) -> str:
    if not path:
        where = "at the top of the scene"
    else:
        where = "in " + (_label(path) if len(path) > 1 or path == ("model",) else f"[{path[0]}]")
    hint = did_you_mean(key, allowed)
    return f"unknown key {key!r} {where}{hint}; the keys allowed there are {', '.join(allowed)}"


def _unknown_processor_key(key: str) -> str:
    close = suggest_parameter(key)
    hint = f" (did you mean {close!r}?)" if close else ""
    names = ", ".join(MODEL_PROCESSOR_PARAMETERS)
    return (
        f"unknown key {key!r} in [processor]{hint}; its keys are XNA's ModelProcessor property "
        f"names: {names}"
    )


def _show(value: Any) -> str:
    """`value` as the scene file spells it, cut to 40 characters."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif value is None:
        text = "null"
    elif isinstance(value, dict):
        text = "a table"
    elif isinstance(value, list):
        text = "[" + ", ".join(_show(v) for v in value) + "]"
    elif isinstance(value, str):
        text = json.dumps(value)
    else:
        text = str(value)
    return text if len(text) <= 40 else text[:37] + "..."


# ---- parameter values -------------------------------------------------------------------------


def numeric_value(value: object) -> npt.NDArray[np.float64] | None:
    """`value` (a number, a bool, or nested lists of them, as TOML or JSON give it) as a float64
    array shaped as written; None if it is anything else, ragged, empty or not finite.

    >>> numeric_value([[1, 0], [0, True]]).tolist()
    [[1.0, 0.0], [0.0, 1.0]]
    >>> numeric_value([1, [2]]) is None
    True
    """
    if not _nested_numbers(value):
        return None
    try:
        array = np.array(value, dtype=np.float64)
    except ValueError:  # ragged rows
        return None
    except OverflowError:  # an integer beyond any float
        return None
    return array if np.isfinite(array).all() else None


def _nested_numbers(value: object) -> bool:
    if isinstance(value, list):
        return bool(value) and all(_nested_numbers(v) for v in value)
    return isinstance(value, bool | int | float)


def load_parameter_file(path: str | PathLike[str]) -> tuple[Value, ...]:
    """The values of a JSON parameter file, {"Name": value, ...}, each located in the file.

    A value is a number, true/false or (nested) lists of numbers; a matrix is a list of its
    rows (HLSL rows, XNA's memory order).

    Raises:
        FxError: if the file is unreadable, not JSON, not one object, or holds another value.
    """
    source = _read_source(Path(path), "parameter file", MAX_PARAMETER_BYTES)
    check_text(source, "JSON", "parameter file")  # nesting and digits the parser would fail on
    try:
        data = json.loads(source.text)
    except json.JSONDecodeError as exc:
        reason = f"{exc.msg[:1].lower()}{exc.msg[1:]}"
        span = Span.point(source, exc.lineno, exc.colno)
        raise FxError.at(
            Code.OPTION, f"the parameter file is not valid JSON: {reason}", span
        ) from None
    if not isinstance(data, dict):
        message = (
            f'the parameter file must hold one object, {{"Name": value, ...}}, not {_show(data)}'
        )
        raise FxError.at(Code.OPTION, message, Span.point(source, 1, 1))
    values = []
    for name, raw in data.items():
        span = _json_key_span(source, name)
        too_big = out_of_range(raw)
        if too_big is not None:
            raise FxError.at(Code.OPTION, f"{name!r}: {_out_of_range(too_big)}", span)
        numbers = numeric_value(raw)
        if numbers is None:
            raise FxError.at(Code.OPTION, f"{name!r} must be {_VALUE_HELP}, not {_show(raw)}", span)
        values.append(Value(name, numbers, span))
    return tuple(values)


def _out_of_range(number: int | float) -> str:
    return (
        f"{describe_number(number)} is out of range: an effect parameter is a 32-bit float, "
        f"finite and at most {FLOAT_MAX:.7g} in magnitude"
    )


def _json_key_span(source: SourceFile, name: str) -> Span:
    match = re.search(rf'"{re.escape(name)}"\s*:', source.text)
    if match is None:
        return Span.point(source, 1, 1)
    line = source.text.count("\n", 0, match.start()) + 1
    col = match.start() - (source.text.rfind("\n", 0, match.start()) + 1) + 1
    return Span(source.name, line, col, line, col + len(name) + 2, source)


def fit_value(
    parameter: EffectParameter, numbers: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]:
    """`numbers` in `parameter`'s shape: as given, or flat in order (a matrix row after row,
    XNA's memory order); an FxError for a texture, sampler or a wrong count."""
    t = parameter.type
    if isinstance(t, Texture | Sampler) or kind_of(t) is None:
        what = (
            "an image file (--texture, or [textures] in a scene)" if isinstance(t, Texture) else ""
        )
        takes = f"give it {what}" if what else "it takes no numbers"
        raise FxError.at(Code.PARAMETER, f"{parameter.name!r} is a {t}: {takes}")
    shape = value_shape(t)
    if numbers.shape == shape:
        return numbers
    if numbers.size == int(np.prod(shape)):
        return numbers.reshape(shape)
    raise FxError.at(
        Code.PARAMETER,
        f"{parameter.name!r} is a {t}: it takes {_count(shape)}, not {numbers.size}",
    )


def _count(shape: tuple[int, ...]) -> str:
    if shape == ():
        return "one number"
    if len(shape) == 2:
        return f"{shape[0] * shape[1]} numbers ({shape[0]} rows of {shape[1]})"
    return f"{int(np.prod(shape))} numbers"
