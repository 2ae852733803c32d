"""The `fxcompat` command: `translate`, `inspect`, `render`, `compare` and `check`.

Every user mistake ends as an `FxError`, printed fxc-style (`file.fx(12,9): error X3004: ...`
with the source line and a caret) on stderr with exit status 1; nothing is written then, and
whatever is written appears whole (see `files.py`). Usage errors exit 2, as argparse does.
`compare` exits 1 when the images differ, so its user errors exit 2 (`fxcompat.compare`).
`translate DIR` and `render DIR` run a batch over a folder (`fxcompat.batch`), and `check`
reports on effects without writing anything (`fxcompat.checking`); this module only wires
their arguments.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from fxcompat.compare import add_compare_arguments, run_compare
from fxcompat.compiler import CompiledEffect, compile_effect
from fxcompat.diagnostics import Code, FxError, Severity
from fxcompat.effect.report import PassUse, describe, render_text
from fxcompat.files import write_text_atomically
from fxcompat.glsl import Translation
from fxcompat.outputs import output_format, translation_files, write_image

if TYPE_CHECKING:  # imported when rendering: fxcompat.scene loads the GL runtime
    from fxcompat.content.processors import ModelProcessorOptions
    from fxcompat.scene_file import Scene, Value

STAGES = ("preprocess", "parse", "typed", "glsl")
FORMATS = ("png", "npy")  # the same as fxcompat.scene_file.FORMATS


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    try:
        return handler(args)
    except FxError as exc:
        print(str(exc), file=sys.stderr)
        return 1


def _parser() -> argparse.ArgumentParser:
    from fxcompat import __version__

    parser = argparse.ArgumentParser(prog="fxcompat", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"fxcompat {__version__}")
    commands = parser.add_subparsers(required=True, metavar="COMMAND")

    translate = commands.add_parser("translate", help="print or write the GLSL of every pass")
    _add_effect_arguments(translate)
    translate.add_argument("-o", "--output", type=Path, help="directory to write the files to")
    translate.add_argument(
        "--stage",
        choices=STAGES,
        default="glsl",
        help="print the output of an earlier stage instead",
    )
    _add_half_pixel_argument(translate)
    _add_batch_arguments(translate)
    translate.set_defaults(handler=run_translate)

    inspect = commands.add_parser(
        "inspect", help="print the effect model: parameters, samplers, techniques, states"
    )
    _add_effect_arguments(inspect)
    inspect.add_argument("--json", action="store_true", help="print it as JSON")
    inspect.set_defaults(handler=run_inspect)

    compare = commands.add_parser(
        "compare", help="compare two images (or two folders of them, with --html)"
    )
    add_compare_arguments(compare)
    compare.set_defaults(handler=run_compare)
    render = commands.add_parser(
        "render", help="render an effect on a model, or a scene file, to a PNG or .npy file"
    )
    _add_effect_arguments(
        render,
        "the .fx file, or a scene file (.toml, see docs/scenes.md); default: XNA's "
        "BasicEffect (effects/BasicEffect.fx)",
        optional=True,
    )
    render.add_argument(
        "--model",
        help="model file (OBJ, glTF/GLB, PLY, STL, OFF, text .x), 'sphere', 'torus', 'quad' "
        "(the full-screen quad in clip space) or 'grid' (a 128x128 plane, y up, to displace)",
    )
    render.add_argument("--texture", action="append", default=[], metavar="NAME=PATH")
    render.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="parameter value: a number, true/false, or comma-separated numbers "
        "(a matrix row after row)",
    )
    render.add_argument(
        "--params",
        action="append",
        default=[],
        type=Path,
        metavar="FILE.json",
        help='parameter values from a JSON object {"Name": value}; --set wins over it',
    )
    render.add_argument(
        "--processor",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="an XNA ModelProcessor property for the model and textures, by its XNA name, as "
        "MGCB's /processorParam: GenerateTangentFrames=true, ColorKeyColor=255,0,255,255, "
        "RotationX=90, Scale=0.5, ... (repeatable)",
    )
    render.add_argument("--technique", help="technique name (default: the first)")
    render.add_argument("--size", metavar="WxH", help="output size (default 512x512)")
    render.add_argument(
        "--clear", metavar="R,G,B,A", help="background colour (default XNA's CornflowerBlue)"
    )
    render.add_argument(
        "--keep-alpha",
        action="store_true",
        help="keep the alpha the shader wrote (default: opaque, as a screen shows)",
    )
    render.add_argument(
        "--format",
        choices=FORMATS,
        help="png (RGBA8) or npy (the RGBA32F pixels as h x w x 4 float32); "
        "default: from the output's suffix",
    )
    render.add_argument(
        "--renderer",
        choices=("gl", "reference"),
        help="gl: OpenGL (default); reference: fxcompat's numpy renderer, which evaluates the "
        "effect itself and needs no GL",
    )
    render.add_argument(
        "--msaa",
        type=int,
        choices=(0, 1, 2, 4, 8, 16),
        default=0,
        metavar="N",
        help="multisampled antialiasing, N samples per pixel (default 0: none)",
    )
    render.add_argument("--timings", action="store_true", help="print the time of each stage")
    render.add_argument("-o", "--output", type=Path, required=True, help="file to write")
    _add_half_pixel_argument(render)
    _add_batch_arguments(render)
    render.set_defaults(handler=run_render)

    check = commands.add_parser(
        "check",
        help="check effects (files, or folders of .fx files): every stage and the GLSL of "
        "every pass in the driver, nothing rendered; exit 1 if any has an error",
    )
    check.add_argument("effects", type=Path, nargs="+", metavar="FX|DIR")
    check.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]")
    check.add_argument(
        "-I", dest="include_dirs", action="append", default=[], type=Path, metavar="DIR"
    )
    check.add_argument("--json", action="store_true", help="print one JSON object instead")
    check.add_argument("--jobs", type=_positive, metavar="N", help=_JOBS_HELP)
    check.set_defaults(handler=run_check)
    return parser


def _add_effect_arguments(
    parser: argparse.ArgumentParser, help: str = "the .fx file", optional: bool = False
) -> None:
    parser.add_argument("effect", type=Path, help=help, nargs="?" if optional else None)
    parser.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]")
    parser.add_argument(
        "-I", dest="include_dirs", action="append", default=[], type=Path, metavar="DIR"
    )


def _add_half_pixel_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--d3d9-half-pixel",
        action="store_true",
        help="emulate D3D9's pixel centres (half a pixel off GL's), to compare with XNA on D3D9",
    )


_JOBS_HELP = "worker processes (default: one per core; 1 works in this process)"


def _add_batch_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--jobs", type=_positive, metavar="N", help=f"with a folder: {_JOBS_HELP}")
    parser.add_argument(
        "--force", action="store_true", help="with a folder: redo every file, ignoring the cache"
    )


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of 1 or more, not {text!r}")
    return value


def _folder_only(args: argparse.Namespace) -> None:
    """--jobs and --force mean something only for a folder."""
    given = [flag for flag in ("jobs", "force") if getattr(args, flag)]
    if given:
        flags = " and ".join(f"--{flag}" for flag in given)
        verb = "applies" if len(given) == 1 else "apply"
        what = f"{str(args.effect)!r} is a single file" if args.effect else "no folder is given"
        raise FxError.at(Code.OPTION, f"{flags} {verb} only to a folder; {what}")


def _run_folder(command: str, args: argparse.Namespace) -> int:
    from fxcompat.batch import Options, run_folder

    if args.output is None:
        raise FxError.at(Code.OPTION, f"{command} of a folder needs -o OUT, the folder to write to")
    options = Options(
        defines=_defines(getattr(args, "defines", [])),
        include_dirs=tuple(getattr(args, "include_dirs", [])),
        half_pixel_offset=args.d3d9_half_pixel,
        force=args.force,
    )
    return run_folder(command, args.effect, args.output, options, args.jobs)


def run_check(args: argparse.Namespace) -> int:
    from fxcompat.checking import run_check as check

    return check(args.effects, _defines(args.defines), args.include_dirs, args.jobs, args.json)


def _defines(items: list[str]) -> dict[str, str]:
    pairs = (item.split("=", 1) if "=" in item else (item, "1") for item in items)
    return {name: value for name, value in pairs}


def _compile(args: argparse.Namespace) -> CompiledEffect:
    compiled = compile_effect(
        args.effect,
        defines=_defines(args.defines),
        include_dirs=args.include_dirs,
        half_pixel_offset=getattr(args, "d3d9_half_pixel", False),
    )
    for warning in compiled.warnings:
        # One line per warning, as fxc prints them; errors get the source line and caret.
        print(warning.render(snippet=False), file=sys.stderr)
    return compiled


# ---- translate -------------------------------------------------------------------------------


def run_translate(args: argparse.Namespace) -> int:
    if args.effect.is_dir():
        if args.stage != "glsl":
            raise FxError.at(Code.OPTION, "--stage prints one effect; give a .fx file with it")
        return _run_folder("translate", args)
    _folder_only(args)
    if args.stage != "glsl":
        print(_earlier_stage(args))
        return 0
    compiled = _compile(args)
    files = translation_files(compiled)
    if args.output is None:
        for name, text in files.items():
            print(f"// ===== {name}\n{text}")
        return 0
    args.output.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        write_text_atomically(args.output / name, text)
        print(args.output / name)
    return 0


def _earlier_stage(args: argparse.Namespace) -> str:
    from fxcompat import ast
    from fxcompat.parse import parse
    from fxcompat.preprocess import preprocess
    from fxcompat.typecheck import check

    pre = preprocess(args.effect, defines=_defines(args.defines), include_dirs=args.include_dirs)
    if args.stage == "preprocess":
        return pre.text
    module = parse(pre)
    if args.stage == "parse":
        return ast.dump(module)
    return ast.dump(check(module).module)


# ---- inspect ---------------------------------------------------------------------------------


def run_inspect(args: argparse.Namespace) -> int:
    compiled = _compile(args)
    uses = pass_uses(compiled.translation)
    if args.json:
        data = {"file": str(args.effect), **describe(compiled.model, uses)}
        print(json.dumps(data, indent=2))
    else:
        print(render_text(compiled.model, uses, str(args.effect)), end="")
    return 0


def pass_uses(translation: Translation) -> dict[tuple[str, str], PassUse]:
    """What each translated pass reads, from its interface: the uniforms are the parameters it
    uses (what fxc's dead-code removal leaves), the samplers come with their textures."""
    return {
        (p.technique, p.name): PassUse(
            tuple(u.name for u in p.interface.uniforms),
            tuple((s.sampler, s.texture) for s in p.interface.samplers),
        )
        for p in translation.passes
    }


# ---- render ----------------------------------------------------------------------------------


def run_render(args: argparse.Namespace) -> int:
    from fxcompat.scene import bind_effect, compile_scene, draw_scene, load_content

    if args.effect is not None and args.effect.is_dir():
        _no_scene_options(args, f"a folder of scene files: each scene in {str(args.effect)!r}")
        return _run_folder("render", args)
    _folder_only(args)
    timings: dict[str, float] = {}
    start = time.perf_counter()
    scene = _scene(args)
    fmt = output_format(scene.format, args.output)
    compiled = compile_scene(scene, half_pixel_offset=args.d3d9_half_pixel)
    _print_warnings(compiled.warnings)
    timings.update(compiled.timings)
    mark = time.perf_counter()
    content = load_content(scene)
    timings["content"] = time.perf_counter() - mark
    mark = time.perf_counter()
    effect = bind_effect(scene, compiled, content)
    image = draw_scene(scene, effect, content, float32=fmt == "npy")
    timings["render"] = time.perf_counter() - mark
    _print_warnings(
        [*content.warnings, *(w for w in effect.warnings if w not in compiled.warnings)]
    )
    mark = time.perf_counter()
    write_image(args.output, image, fmt)
    timings["write"] = time.perf_counter() - mark
    timings["total"] = time.perf_counter() - start
    print(args.output)
    if args.timings:
        for stage, seconds in timings.items():
            print(f"  {stage:<11} {seconds * 1000:8.1f} ms")
    return 0


def _print_warnings(diagnostics: Sequence[Any]) -> None:
    for warning in diagnostics:
        if warning.severity is Severity.WARNING:  # one line each, as fxc prints them
            print(warning.render(snippet=False), file=sys.stderr)


# The options a scene file replaces, by argparse destination; given with a scene, they are an
# error rather than silently ignored or merged.
_SCENE_OPTIONS = {
    "model": "--model",
    "texture": "--texture",
    "processor": "--processor",
    "set": "--set",
    "params": "--params",
    "technique": "--technique",
    "size": "--size",
    "clear": "--clear",
    "keep_alpha": "--keep-alpha",
    "format": "--format",
    "msaa": "--msaa",
    "renderer": "--renderer",
    "defines": "-D",
    "include_dirs": "-I",
}


def is_scene_file(path: Path) -> bool:
    return path.suffix.lower() == ".toml"


def _scene(args: argparse.Namespace) -> Scene:
    from fxcompat.scene_file import load_scene

    if args.effect is None or not is_scene_file(args.effect):
        return scene_from_options(args)
    _no_scene_options(args, f"a scene file: {str(args.effect)!r}")
    return load_scene(args.effect)


def _no_scene_options(args: argparse.Namespace, what: str) -> None:
    given = [flag for dest, flag in _SCENE_OPTIONS.items() if getattr(args, dest)]
    if given:
        raise FxError.at(
            Code.OPTION,
            f"{', '.join(given)} cannot be used with {what} "
            "gives the models, values and output itself",
        )


def scene_from_options(args: argparse.Namespace) -> Scene:
    """The `Scene` that `render [FX] --model M [options]` describes: one model at the origin,
    the default camera (none for the quad: it is in clip space); without FX, BasicEffect."""
    from fxcompat.runtime import CORNFLOWER_BLUE
    from fxcompat.scene_file import (
        BASIC_EFFECT,
        BUILTIN_MODELS,
        Camera,
        Model,
        Scene,
        TextureFile,
        load_parameter_file,
    )

    if args.model is None:
        raise FxError.at(
            Code.OPTION, "render needs --model (a model file, sphere, torus, quad or grid)"
        )
    source = args.model if args.model in BUILTIN_MODELS else Path(args.model)
    values = [v for path in args.params for v in load_parameter_file(path)]
    values += [parse_setting(item) for item in args.set]
    textures = [TextureFile(name, Path(path)) for name, path in map(_pair, args.texture)]
    r, g, b, a = parse_numbers(args.clear, "--clear", 4) if args.clear else CORNFLOWER_BLUE
    return Scene(
        effect=BASIC_EFFECT if args.effect is None else args.effect,
        models=(Model(source),),
        technique=args.technique,
        defines=_defines(args.defines),
        include_dirs=tuple(args.include_dirs),
        size=parse_size(args.size or "512x512"),
        format=args.format,
        keep_alpha=args.keep_alpha,
        samples=args.msaa,
        renderer=args.renderer or "gl",
        camera=None if source == "quad" else Camera(),
        values=tuple(values),
        textures=tuple(textures),
        clear=(r, g, b, a),
        processor=parse_processor_options(args.processor),
    )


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
        name, text = _pair(item)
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


def _pair(item: str) -> tuple[str, str]:
    name, sep, value = item.partition("=")
    if not sep or not name:
        raise FxError.at(Code.OPTION, f"expected NAME=VALUE, got {item!r}")
    return name, value


def parse_size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise FxError.at(Code.OPTION, f"--size must look like 512x512, not {text!r}") from None
    if not (0 < width <= 16384 and 0 < height <= 16384):
        raise FxError.at(Code.OPTION, f"--size must be 1..16384 pixels per side, not {text!r}")
    return width, height


def parse_numbers(text: str, what: str, count: int | None = None) -> list[float]:
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise FxError.at(Code.OPTION, f"{what}: {text!r} is not a list of numbers") from None
    if count is not None and len(values) != count:
        raise FxError.at(Code.OPTION, f"{what}: expected {count} numbers, got {len(values)}")
    if not all(np.isfinite(values)):
        raise FxError.at(Code.OPTION, f"{what}: {text!r} has a value that is not finite")
    return values


def parse_setting(item: str) -> Value:
    """A `--set NAME=VALUE` as a scene `Value`: true/false, or comma-separated numbers given
    flat (a matrix row after row, HLSL rows = XNA's memory order; shaped by the parameter)."""
    from fxcompat.scene_file import Value

    name, text = _pair(item)
    word = text.strip().lower()
    if word in ("true", "false"):
        return Value(name, np.array(1.0 if word == "true" else 0.0))
    return Value(name, np.asarray(parse_numbers(text, f"--set {name}"), dtype=np.float64))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
