"""`fxcompat render`'s options as a `Scene`: `--model`, `--texture`, `--set`, `--params`,
`--processor` and the output options parsed and checked, and the output options laid over a
scene file's `[output]` table.

Every mistake is an `FxError` (code E0300) naming the option; a file the user names that does
not exist is reported before anything else is opened, so a missing model is never hidden
behind a message about the default effect. The argparse wiring is `fxcompat.cli`'s.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fxcompat.diagnostics import Code, FxError
from fxcompat.files import file_kind
from fxcompat.suggest import did_you_mean

if TYPE_CHECKING:  # importing fxcompat.scene_file loads the runtime: only when rendering
    from fxcompat.content.processors import ModelProcessorOptions
    from fxcompat.scene_file import Scene, Value

DEFAULT_SIZE = "512x512"
NEEDS_MODEL = (
    "render --strict needs --model (a model file, sphere, torus, quad, grid or particles); "
    "only an effect whose vertex shader writes PSIZE gets the particle cloud without one "
    "(without --strict, the preview rig picks a model)"
)

# Options of `render` that say what to draw. A scene file says that itself, so given with one
# they are an error rather than silently ignored or merged (by argparse destination).
CONTENT_OPTIONS = {
    "model": "--model",
    "texture": "--texture",
    "processor": "--processor",
    "set": "--set",
    "params": "--params",
    "technique": "--technique",
    "defines": "-D",
    "include_dirs": "-I",
    "include_root": "--include-root",
}
# Options that say how to draw it: with a scene file they replace its [output] values, as
# every renderer's command line overrides its scene's output settings.
OUTPUT_OPTIONS = {
    "size": "--size",
    "clear": "--clear",
    "keep_alpha": "--keep-alpha",
    "format": "--format",
    "msaa": "--msaa",
    "renderer": "--renderer",
    "png_compression": "--png-compression",
}


def given(args: argparse.Namespace, options: dict[str, str]) -> list[str]:
    """The flags of `options` that the command line set."""
    return [flag for dest, flag in options.items() if _set(getattr(args, dest))]


def _set(value: Any) -> bool:
    return value is not None and value is not False and value != []


def scene_from_options(args: argparse.Namespace) -> Scene:
    """The `Scene` that `render [FX] --model M [options]` describes: one model at the origin,
    the default camera (none for the quad: it is in clip space); without FX, BasicEffect."""
    from fxcompat.scene_file import (
        BUILTIN_MODELS,
        TextureFile,
        load_parameter_file,
        one_model_scene,
    )

    if args.effect is not None:
        require_file(args.effect, "effect")
    if args.model is None and args.effect is None and args.strict:
        raise FxError.at(Code.OPTION, NEEDS_MODEL)
    # Without --model the model is chosen once the effect is compiled: the preview rig's
    # (`fxcompat.preview.choose_model`), or with --strict the particle cloud for an effect
    # whose vertex shader writes PSIZE (`require_point_effect`).
    model = "particles" if args.model is None else args.model
    source = model if model in BUILTIN_MODELS else require_file(Path(model), "model")
    textures = [
        TextureFile(name, require_file(Path(path), f"texture {name}"))
        for name, path in map(parse_pair, args.texture)
    ]
    values = [v for path in args.params for v in load_parameter_file(path)]
    values += [parse_setting(item) for item in args.set]
    scene = one_model_scene(
        args.effect,
        source,
        technique=args.technique,
        defines=parse_defines(args.defines),
        include_dirs=tuple(args.include_dirs),
        include_root=args.include_root,
        values=tuple(values),
        textures=tuple(textures),
        processor=parse_processor_options(args.processor),
    )
    return with_output_options(scene, args)


def require_point_effect(writes_point_size: bool) -> None:
    """With --strict and without --model, only an effect that draws points gets a model (the
    particle cloud): anything else needs one."""
    if not writes_point_size:
        raise FxError.at(Code.OPTION, NEEDS_MODEL)


def with_output_options(scene: Scene, args: argparse.Namespace) -> Scene:
    """`scene` with the output options the command line gives in place of its own."""
    changes: dict[str, Any] = {}
    if args.size is not None:
        changes["size"] = parse_size(args.size)
    if args.clear is not None:
        r, g, b, a = parse_numbers(args.clear, "--clear", 4)
        changes["clear"] = (r, g, b, a)
    if args.keep_alpha is not None:
        changes["keep_alpha"] = args.keep_alpha
    if args.format is not None:
        changes["format"] = args.format
    if args.msaa is not None:
        changes["samples"] = args.msaa
    if args.renderer is not None:
        changes["renderer"] = args.renderer
    if args.png_compression is not None:
        changes["png_compression"] = args.png_compression
    return replace(scene, **changes) if changes else scene


def require_file(path: Path, what: str) -> Path:
    """`path` if it names a file; else the error a student understands, before anything is
    opened (a folder, or a name that is not there, with the closest name beside it)."""
    if path.is_file():
        return path
    kind = file_kind(path)
    if kind is not None:  # a folder, a FIFO, a device: said as such, and never opened
        raise FxError.at(Code.OPTION, f"the {what} {str(path)!r} is {kind}, not a regular file")
    folder = path.parent
    nearby = [p.name for p in folder.iterdir()] if folder.is_dir() else []
    where = "" if folder.is_dir() else f" (there is no folder {str(folder)!r} either)"
    raise FxError.at(
        Code.OPTION,
        f"the {what} {str(path)!r} does not exist{where}{did_you_mean(path.name, nearby)}",
    )


def parse_defines(items: Sequence[str]) -> dict[str, str]:
    """`-D NAME[=VALUE]` items: NAME alone is 1, as fxc's /D takes it."""
    pairs = (item.split("=", 1) if "=" in item else (item, "1") for item in items)
    return {name: value for name, value in pairs}


def parse_processor_options(items: Sequence[str]) -> ModelProcessorOptions:
    """`--processor NAME=VALUE` items as ModelProcessor options; a later NAME wins."""
    from fxcompat.content.processors import (
        MODEL_PROCESSOR_PARAMETERS,
        ModelProcessorOptions,
        model_parameter,
        parse_model_parameter,
        suggest_parameter,
    )

    changes = {}
    for item in items:
        name, text = parse_pair(item)
        try:
            field, value = model_parameter(name, parse_model_parameter(name, text))
        except KeyError:
            close = suggest_parameter(name)
            hint = f" (did you mean {close!r}?)" if close else ""
            raise FxError.at(
                Code.OPTION,
                f"--processor: unknown ModelProcessor property {name!r}{hint}; the properties "
                f"are {', '.join(MODEL_PROCESSOR_PARAMETERS)}",
            ) from None
        except ValueError as exc:
            raise FxError.at(Code.OPTION, f"--processor {name} {exc}, not {text!r}") from None
        changes[field] = value
    return ModelProcessorOptions(**changes)


def parse_pair(item: str) -> tuple[str, str]:
    name, sep, value = item.partition("=")
    if not sep or not name:
        raise FxError.at(Code.OPTION, f"expected NAME=VALUE, got {item!r}")
    return name, value


def parse_size(text: str) -> tuple[int, int]:
    from fxcompat.scene_file import MAX_SIDE

    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise FxError.at(Code.OPTION, f"--size must look like 512x512, not {text!r}") from None
    if not (0 < width <= MAX_SIDE and 0 < height <= MAX_SIDE):
        raise FxError.at(Code.OPTION, f"--size must be 1..{MAX_SIDE} pixels per side, not {text!r}")
    return width, height


def parse_numbers(text: str, what: str, count: int | None = None) -> list[float]:
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise FxError.at(Code.OPTION, f"{what}: {text!r} is not a list of numbers") from None
    if count is not None and len(values) != count:
        raise FxError.at(Code.OPTION, f"{what}: expected {count} numbers, got {len(values)}")
    if not all(math.isfinite(v) for v in values):
        raise FxError.at(Code.OPTION, f"{what}: {text!r} has a value that is not finite")
    return values


def parse_setting(item: str) -> Value:
    """A `--set NAME=VALUE` as a scene `Value`: true/false, or comma-separated numbers given
    flat (a matrix row after row, HLSL rows = XNA's memory order; shaped by the parameter)."""
    import numpy as np

    from fxcompat.data_bounds import FLOAT_MAX, out_of_range
    from fxcompat.scene_file import Value

    name, text = parse_pair(item)
    word = text.strip().lower()
    if word in ("true", "false"):
        return Value(name, np.array(1.0 if word == "true" else 0.0))
    numbers = parse_numbers(text, f"--set {name}")
    too_big = out_of_range(numbers)
    if too_big is not None:  # a parameter is a 32-bit float: it would be infinite
        message = (
            f"--set {name}: {too_big!r} is out of range for a parameter (at most {FLOAT_MAX:.7g})"
        )
        raise FxError.at(Code.OPTION, message)
    return Value(name, np.asarray(numbers, dtype=np.float64))
