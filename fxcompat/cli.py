"""The `fxcompat` command: `translate`, `inspect` and `render`.

Every user mistake ends as an `FxError`, printed fxc-style (`file.fx(12,9): error X3004: ...`
with the source line and a caret) on stderr with exit status 1; nothing is written then, and
whatever is written appears whole (see `files.py`). Usage errors exit 2, as argparse does.
"""

from __future__ import annotations

import argparse
import io
import json
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.compiler import CompiledEffect, compile_effect
from fxcompat.diagnostics import Code, FxError, Severity
from fxcompat.effect.report import PassUse, describe, render_text
from fxcompat.files import write_bytes_atomically, write_text_atomically
from fxcompat.glsl import PassGLSL, Translation

STAGES = ("preprocess", "parse", "typed", "glsl")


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
    translate.set_defaults(handler=run_translate)

    inspect = commands.add_parser(
        "inspect", help="print the effect model: parameters, samplers, techniques, states"
    )
    _add_effect_arguments(inspect)
    inspect.add_argument("--json", action="store_true", help="print it as JSON")
    inspect.set_defaults(handler=run_inspect)

    render = commands.add_parser("render", help="render the effect on a model to a PNG")
    _add_effect_arguments(render)
    render.add_argument(
        "--model",
        required=True,
        help="model file (OBJ, glTF/GLB, PLY, STL, OFF) or 'sphere' / 'torus'",
    )
    render.add_argument("--texture", action="append", default=[], metavar="NAME=PATH")
    render.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="parameter value: a number or comma-separated numbers",
    )
    render.add_argument("--technique", help="technique name (default: the first)")
    render.add_argument("--size", default="512x512", metavar="WxH")
    render.add_argument(
        "--clear",
        default="0.392,0.584,0.929,1",
        metavar="R,G,B,A",
        help="background colour (default XNA's CornflowerBlue)",
    )
    render.add_argument(
        "--keep-alpha",
        action="store_true",
        help="keep the alpha the shader wrote (default: opaque, as a screen shows)",
    )
    render.add_argument("--timings", action="store_true", help="print the time of each stage")
    render.add_argument("-o", "--output", type=Path, required=True, help="PNG file to write")
    _add_half_pixel_argument(render)
    render.set_defaults(handler=run_render)
    return parser


def _add_effect_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("effect", type=Path, help="the .fx file")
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


def translation_files(compiled: CompiledEffect) -> dict[str, str]:
    """File name -> text: `<technique>.<pass>.vert/.frag`, `adaptations.txt`, `interface.json`."""
    files: dict[str, str] = {}
    for p in compiled.translation.passes:
        stem = f"{p.technique}.{p.name}"
        files[f"{stem}.vert"] = p.vertex
        files[f"{stem}.frag"] = p.fragment
    adaptations = compiled.translation.adaptations
    files["adaptations.txt"] = "".join(f"- {line}\n" for line in adaptations)
    interfaces = {f"{p.technique}.{p.name}": interface_json(p) for p in compiled.translation.passes}
    files["interface.json"] = json.dumps(interfaces, indent=2) + "\n"
    return files


def interface_json(p: PassGLSL) -> dict[str, Any]:
    """A pass's interface as plain JSON data."""
    i = p.interface
    return {
        "attributes": [vars_of(a) for a in i.attributes],
        "varyings": [{**vars_of(v), "type": str(v.type)} for v in i.varyings],
        "outputs": [vars_of(o) for o in i.outputs],
        "uniforms": [
            {"name": u.name, "glsl_name": u.glsl_name, "type": str(u.type)} for u in i.uniforms
        ],
        "samplers": [vars_of(s) for s in i.samplers],
        "renames": i.renames,
    }


def vars_of(record: Any) -> dict[str, Any]:
    return {name: getattr(record, name) for name in record.__slots__}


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
    from fxcompat.runtime import Effect, render_effect

    timings: dict[str, float] = {}
    start = time.perf_counter()
    compiled = _compile(args)
    timings.update(compiled.timings)
    size = parse_size(args.size)
    clear = parse_numbers(args.clear, "--clear", 4)
    mark = time.perf_counter()
    mesh = _model(args.model)
    textures = {name: _texture(path) for name, path in map(_pair, args.texture)}
    timings["content"] = time.perf_counter() - mark
    mark = time.perf_counter()
    effect = Effect(compiled)
    if args.technique:
        effect.current_technique = effect.techniques[args.technique]
    explicit = set_parameters(effect, args.set, textures)
    set_default_camera(effect, size, explicit)
    image = render_effect(effect, mesh, size, tuple(clear))  # type: ignore[arg-type]
    timings["render"] = time.perf_counter() - mark
    for warning in effect.warnings:
        if warning.severity is Severity.WARNING and warning not in compiled.warnings:
            print(warning.render(snippet=False), file=sys.stderr)
    if not args.keep_alpha:
        image[..., 3] = 255
    mark = time.perf_counter()
    write_png(args.output, image)
    timings["write"] = time.perf_counter() - mark
    timings["total"] = time.perf_counter() - start
    print(args.output)
    if args.timings:
        for stage, seconds in timings.items():
            print(f"  {stage:<11} {seconds * 1000:8.1f} ms")
    return 0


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


def _model(spec: str) -> Any:
    from fxcompat.content import load_model, torus, uv_sphere, y_up

    if spec == "sphere":
        return y_up(uv_sphere())
    if spec == "torus":
        return y_up(torus())
    return load_model(spec)


def _texture(path: str) -> Any:
    from fxcompat.content import load_texture

    return load_texture(path)


def set_parameters(effect: Any, items: list[str], textures: dict[str, Any]) -> set[str]:
    """Apply --set and --texture values; returns the names set explicitly."""
    explicit = set()
    for name, data in textures.items():
        effect.parameters[name].set_value(data)
        explicit.add(name)
    for name, text in map(_pair, items):
        parameter = effect.parameters[name]
        values = np.asarray(parse_numbers(text, f"--set {name}"))
        shape = np.asarray(parameter.value).shape if parameter.value is not None else ()
        # Numbers are given flat, row after row for matrices (XNA memory order).
        parameter.set_value(values.reshape(shape) if values.size == np.prod(shape) else values)
        explicit.add(name)
    return explicit


# The camera `render` gives an effect whose parameters follow XNA's usual names or semantics,
# unless --set gives them: a model at the origin seen from (0, 0, 3), 45 degree field of view.
DEFAULT_EYE = (0.0, 0.0, 3.0)


def set_default_camera(effect: Any, size: tuple[int, int], explicit: set[str]) -> None:
    from fxcompat.runtime import xna

    world = xna.identity()
    view = xna.create_look_at(DEFAULT_EYE, (0, 0, 0), (0, 1, 0))
    projection = xna.create_perspective_field_of_view(np.pi / 4, size[0] / size[1], 0.1, 100.0)
    values = {
        "WORLD": world,
        "VIEW": view,
        "PROJECTION": projection,
        "WORLDVIEWPROJECTION": world @ view @ projection,
        "WORLDVIEW": world @ view,
        "VIEWPROJECTION": view @ projection,
        "EYEPOSITION": np.asarray(DEFAULT_EYE),
        "CAMERAPOSITION": np.asarray(DEFAULT_EYE),
    }
    for parameter in effect.parameters:
        key = (parameter.semantic or parameter.name).upper()
        if parameter.name in explicit or key not in values:
            continue
        value = values[key]
        if np.asarray(parameter.value).shape == value.shape:
            parameter.set_value(value)


def write_png(path: Path, image: npt.NDArray[np.uint8]) -> None:
    """Write an (h, w, 4) uint8 image as PNG, atomically."""
    from PIL import Image

    if path.parent and not path.parent.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    Image.fromarray(image, "RGBA").save(buffer, format="PNG")
    write_bytes_atomically(path, buffer.getvalue())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
