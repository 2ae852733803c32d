"""The `fxcompat` command: `translate`, `inspect`, `render`, `compare`, `check` and `examples`.

Every user mistake ends as an `FxError`, printed fxc-style (`file.fx(12,9): error X3004: ...`
with the source line and a caret) on stderr with exit status 1; nothing is written then, and
whatever is written appears whole (see `files.py`). Usage errors exit 2, as argparse does.
`compare` exits 1 when the images differ, so its user errors exit 2 (`fxcompat.compare`).
`translate DIR` and `render DIR` run a batch over a folder (`fxcompat.batch`), and `check`
reports on effects without writing anything (`fxcompat.checking`); this module only wires
their arguments. It imports the stages a command uses when that command runs, so
`fxcompat --version` and `--help` load nothing of the pipeline.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fxcompat.diagnostics import Code, Diagnostic, FxError, Severity, WarningPolicy, escaped
from fxcompat.records import record
from fxcompat.render_options import (
    CONTENT_OPTIONS,
    DEFAULT_SIZE,
    OUTPUT_OPTIONS,
    given,
    parse_defines,
    require_point_effect,
    scene_from_options,
    with_output_options,
)

if TYPE_CHECKING:
    from fxcompat.compiler import CompiledEffect
    from fxcompat.effect.report import PassUse
    from fxcompat.glsl import Translation
    from fxcompat.preview import Binding
    from fxcompat.scene_file import Scene

STAGES = ("preprocess", "parse", "typed", "glsl")
FORMATS = ("png", "npy")  # the same as fxcompat.scene_file.FORMATS
RENDERERS = ("gl", "reference")  # the same as fxcompat.scene_file.RENDERERS
SAMPLE_COUNTS = (0, 1, 2, 4, 8, 16)  # the same as fxcompat.scene_file.SAMPLE_COUNTS

# Each subcommand's help ends with examples and what its exit status means.
_EXIT_STATUS = (
    "exit status: 0 done; 1 a mistake in the input (the message says what and where), or a "
    "file of a folder failed; 2 a usage error"
)
_EPILOGS = {
    "translate": (
        "examples:\n"
        "  fxcompat translate effects/NormalMap.fx               print both shaders\n"
        "  fxcompat translate effects/NormalMap.fx -o out/glsl   write them, with the report\n"
        "  fxcompat translate lab.fx -D LIGHTS=3 --stage preprocess\n"
        "  fxcompat translate labs/ -o out/glsl                  every .fx under labs/\n"
    ),
    "inspect": (
        "examples:\n"
        "  fxcompat inspect effects/NormalMap.fx\n"
        "  fxcompat inspect effects/NormalMap.fx --json\n"
    ),
    "render": (
        "examples:\n"
        "  fxcompat render lab.fx -o lab.png                     the preview rig fills in the\n"
        "                                                        rest and lists its guesses\n"
        "  fxcompat render --model torus -o basic.png            BasicEffect, lit\n"
        "  fxcompat render effects/NormalMap.fx --model sphere \\\n"
        "      --texture ColorMap=textures/brick_color.png \\\n"
        "      --texture NormalMap=textures/brick_normal.png -o normalmap.png\n"
        "  fxcompat render scenes/NormalMap.toml --size 1024x1024 -o big.png\n"
        "  fxcompat render scenes/ -o out/renders                every scene under scenes/\n"
    ),
    "compare": (
        "examples:\n"
        "  fxcompat compare expected.png mine.png --diff diff.png\n"
        "  fxcompat compare expected/ submitted/ --html report.html --tolerance 3\n"
    ),
    "check": (
        "examples:\n"
        "  fxcompat check effects/NormalMap.fx\n"
        "  fxcompat check submissions/ -W error --json > check.json\n"
    ),
    "examples": (
        "example:\n"
        "  fxcompat examples lab && cd lab && fxcompat render scenes/NormalMap.toml -o n.png\n"
    ),
}
_STATUS = {
    "compare": "exit status: 0 the images match; 1 they differ; 2 any mistake (a missing or "
    "unreadable file, different sizes, an option out of range, a usage error)",
    "check": "exit status: 0 no effect has an error (warnings allowed, unless -W error); 1 some "
    "effect has an error; 2 a usage error",
    "examples": "exit status: 0 copied; 1 a file is already there (nothing copied) or the "
    "folder cannot be written; 2 a usage error",
}


def main(argv: Sequence[str] | None = None) -> int:
    arguments = sys.argv[1:] if argv is None else list(argv)
    if arguments[:1] == ["--version"]:
        # What argparse's version action would print, without building every command's
        # options first: a script asking for the version pays for nothing else.
        from fxcompat import __version__

        print(f"fxcompat {__version__}")
        return 0
    parser = _parser()
    args = parser.parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    from fxcompat.files import guarding_inputs

    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        try:
            with guarding_inputs():  # no output replaces a file the command read
                return handler(args)
        except FxError as exc:
            print(str(exc), file=sys.stderr)
            return 1


def _show_warning(message: Warning | str, *_: Any, **__: Any) -> None:
    """A Python warning (the reference renderer's, or one a library gives) as one of ours:
    `warning: MESSAGE`, without the path and source line of the code that warned."""
    print(escaped(f"warning: {message}"), file=sys.stderr)


def _parser() -> argparse.ArgumentParser:
    from fxcompat import __version__

    parser = argparse.ArgumentParser(
        prog="fxcompat",
        description=__doc__.splitlines()[0],
        epilog="`fxcompat COMMAND --help` shows a command's options, examples and exit codes.",
    )
    parser.add_argument("--version", action="version", version=f"fxcompat {__version__}")
    commands = parser.add_subparsers(required=True, metavar="COMMAND")
    compiling = [_effect_options(), _report_options()]  # the options of commands that compile

    def command(name: str, help: str, parents: list[argparse.ArgumentParser]) -> Any:
        return commands.add_parser(
            name,
            help=help,
            description=help[:1].upper() + help[1:] + ".",
            parents=parents,
            epilog=_EPILOGS[name] + "\n" + _STATUS.get(name, _EXIT_STATUS),
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )

    _translate_arguments(command("translate", "print or write the GLSL of every pass", compiling))
    inspect = command(
        "inspect",
        "print the effect model: parameters, samplers, techniques, states",
        compiling,
    )
    inspect.add_argument("effect", type=Path, metavar="FX", help="the .fx file")
    inspect.add_argument("--json", action="store_true", help="print it as JSON")
    inspect.set_defaults(handler=run_inspect)
    _compare_arguments(command("compare", "compare two images, or two folders of them", []))
    _render_arguments(
        command(
            "render",
            "render an effect on a model, or a scene file, to a PNG or .npy file",
            compiling,
        )
    )
    _check_arguments(
        command(
            "check",
            "check effects (files, or folders of .fx files): every stage and the GLSL of "
            "every pass in the driver, nothing rendered; exit 1 if any has an error",
            compiling,
        )
    )
    examples = command(
        "examples",
        "copy the lecture's effects, models, textures and scenes into a folder to start from",
        [],
    )
    examples.add_argument("folder", type=Path, metavar="DIR", help="the folder (made if missing)")
    examples.add_argument(
        "--force", action="store_true", help="replace files of the same name that are there"
    )
    examples.set_defaults(handler=run_examples)
    return parser


def _effect_options() -> argparse.ArgumentParser:
    options = argparse.ArgumentParser(add_help=False)
    options.add_argument(
        "-D",
        dest="defines",
        action="append",
        default=[],
        metavar="NAME[=VALUE]",
        help="define a macro, as fxc's /D: NAME alone is 1, 'F(a)=TEXT' is function-like "
        "(repeatable)",
    )
    options.add_argument(
        "-I",
        dest="include_dirs",
        action="append",
        default=[],
        type=Path,
        metavar="DIR",
        help="a folder #include searches after the including file's own; it may lie outside "
        "the include root (repeatable)",
    )
    options.add_argument(
        "--include-root",
        type=Path,
        metavar="DIR",
        help="the folder #include may read from (with the -I folders); it must hold the effect. "
        "Default: a folder command's folder, else the current folder when the effect is under "
        "it, else the effect's folder",
    )
    return options


def _report_options() -> argparse.ArgumentParser:
    options = argparse.ArgumentParser(add_help=False)
    options.add_argument(
        "-q",
        "--quiet",
        action="store_true",
        help="print only errors (and what was asked for): no warnings, no paths written, "
        "no progress or totals",
    )
    options.add_argument(
        "-W",
        dest="warning_actions",
        action="append",
        default=[],
        metavar="ACTION[:CODE]",
        help="what to do with warnings, as fxc's /WX: 'error' makes them errors (the command "
        "fails and writes nothing), 'ignore' drops them, 'default' prints them; ':CODE' for "
        "one code only, e.g. -W ignore:X3206 (repeatable, later wins)",
    )
    options.add_argument(
        "--no-warnings", action="store_true", help="print no warnings (the same as -W ignore)"
    )
    return options


def _translate_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "effect", type=Path, metavar="FX|DIR", help="the .fx file, or a folder of them"
    )
    parser.add_argument(
        "-o", "--output", type=Path, help="folder to write the files to (default: print them)"
    )
    parser.add_argument(
        "--stage",
        choices=STAGES,
        default="glsl",
        help="print the output of an earlier stage instead",
    )
    _add_half_pixel_argument(parser)
    _add_batch_arguments(parser)
    parser.set_defaults(handler=run_translate)


def _compare_arguments(parser: argparse.ArgumentParser) -> None:
    # Defaults are None and filled in by fxcompat.compare, which owns them (and numpy).
    parser.add_argument("a", type=Path, help="image A (PNG or .npy), or a folder with --html")
    parser.add_argument("b", type=Path, help="image B, or a folder with --html")
    parser.add_argument("--diff", type=Path, metavar="OUT.png", help="write the heat-map here")
    parser.add_argument(
        "--tolerance",
        type=float,
        metavar="T",
        help="largest channel difference that still matches, in 8-bit steps "
        "(1/255 units; default 2)",
    )
    parser.add_argument(
        "--allow-share",
        type=float,
        default=0.0,
        metavar="S",
        help="share of pixels (0-1) allowed over the tolerance (default 0: none)",
    )
    parser.add_argument(
        "--scale",
        type=float,
        metavar="E",
        help="the error the heat-map shows as white, in 8-bit steps (default 64)",
    )
    parser.add_argument(
        "--html", type=Path, metavar="REPORT.html", help="compare two folders into one page"
    )
    _add_png_argument(parser, "; for the heat-map and the HTML report's images")
    parser.set_defaults(handler=run_compare)


def _render_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "effect",
        type=Path,
        nargs="?",
        metavar="FX|SCENE|DIR",
        help="the .fx file, a scene file (.toml, see docs/scenes.md), or a folder of scene "
        "files; default: XNA's BasicEffect (fxcompat's effects/BasicEffect.fx)",
    )
    parser.add_argument(
        "--model",
        help="model file (OBJ, glTF/GLB, PLY, STL, OFF, text .x), 'sphere', 'torus', 'quad' "
        "(the full-screen quad in clip space), 'grid' (a 128x128 plane, y up, to displace) or "
        "'particles' (a point cloud filling every input the vertex shader reads, drawn as "
        "point sprites); without it, an effect whose vertex shader writes PSIZE gets "
        "'particles', one that draws in clip space (no vertex shader, or one handing "
        "POSITION on) 'quad', any other 'sphere' (with --strict, only the first)",
    )
    parser.add_argument(
        "--texture",
        action="append",
        default=[],
        metavar="NAME=PATH",
        help="set texture parameter NAME from an image file (PNG, JPEG, BMP), processed as "
        "XNA's content pipeline does (repeatable)",
    )
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="parameter value: a number, true/false, or comma-separated numbers "
        "(a matrix row after row; repeatable)",
    )
    parser.add_argument(
        "--params",
        action="append",
        default=[],
        type=Path,
        metavar="FILE.json",
        help='parameter values from a JSON object {"Name": value}; --set wins over it',
    )
    parser.add_argument(
        "--processor",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="an XNA ModelProcessor property for the model and textures, by its XNA name, as "
        "MGCB's /processorParam: GenerateTangentFrames=true, ColorKeyColor=255,0,255,255, "
        "RotationX=90, Scale=0.5, ... (repeatable)",
    )
    parser.add_argument("--technique", help="technique name (default: the first)")
    parser.add_argument(
        "--allow-outside",
        action="append",
        default=[],
        type=Path,
        metavar="DIR",
        help="a folder outside the scene's root that a scene file (or each scene of a folder) "
        "may read its effect, models, textures and include folders from; repeatable. A scene "
        "reads only inside its root otherwise (paths given on the command line are not "
        "confined)",
    )
    parser.add_argument(
        "--strict",
        action="store_true",
        help="no preview rig: parameters and textures nobody gives stay zero and black, as XNA "
        "leaves them, and an effect needs --model (unless it writes PSIZE); by default the "
        "rig fills in transforms, the camera and a key light, SAS values, placeholder "
        "textures and the model, and lists each guess on stderr; with a scene file, replaces "
        "its strict key",
    )
    parser.add_argument(
        "--json",
        action="store_true",
        help='print one JSON object instead of the output path: {"output": PATH, "bindings": '
        '[{"parameter", "guess", "by", "text"}, ...]}, every value the preview rig filled in',
    )
    _output_arguments(parser)
    parser.add_argument("--timings", action="store_true", help="print the time of each stage")
    parser.add_argument("-o", "--output", type=Path, required=True, help="file to write")
    _add_half_pixel_argument(parser)
    _add_batch_arguments(parser)
    parser.set_defaults(handler=run_render)


def _output_arguments(parser: argparse.ArgumentParser) -> None:
    """The options that also override a scene file's [output] table."""
    scene = "; with a scene file, replaces its [output] value"
    parser.add_argument(
        "--size", metavar="WxH", help=f"output size (default {DEFAULT_SIZE}){scene}"
    )
    parser.add_argument(
        "--clear",
        metavar="R,G,B,A",
        help=f"background colour, 0-1 each (default XNA's CornflowerBlue){scene}",
    )
    parser.add_argument(
        "--keep-alpha",
        action=argparse.BooleanOptionalAction,
        help="keep the alpha the shader wrote (default: opaque, as a screen shows)" + scene,
    )
    parser.add_argument(
        "--format",
        choices=FORMATS,
        help="png (RGBA8) or npy (the RGBA32F pixels as h x w x 4 float32); "
        f"default: from the output's suffix{scene}",
    )
    parser.add_argument(
        "--renderer",
        choices=RENDERERS,
        help="gl: OpenGL (default); reference: fxcompat's numpy renderer, which evaluates the "
        f"effect itself and needs no GL{scene}",
    )
    parser.add_argument(
        "--msaa",
        type=int,
        choices=SAMPLE_COUNTS,
        metavar="N",
        help=f"multisampled antialiasing, N samples per pixel (default 0: none){scene}",
    )
    _add_png_argument(parser, f"; with a folder, for every scene's PNG{scene}")


def _add_png_argument(parser: argparse.ArgumentParser, where: str) -> None:
    from fxcompat.png import DEFAULT_PNG_COMPRESSION

    parser.add_argument(
        "--png-compression",
        type=_png_compression,
        metavar="N",
        help="the zlib level PNGs are written with, 0 (none, the largest file) to 9 (the "
        f"smallest, the slowest; default {DEFAULT_PNG_COMPRESSION}, for speed); the pixels are "
        f"the same at every level{where}",
    )


def _check_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "effects",
        type=Path,
        nargs="+",
        metavar="FX|DIR",
        help="the effects to check: .fx files, or folders whose .fx files are all checked",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object instead")
    parser.add_argument("--jobs", type=_positive, metavar="N", help=_JOBS_HELP)
    parser.add_argument("--timeout", type=_seconds, metavar="SECONDS", help=_TIMEOUT_HELP)
    parser.set_defaults(handler=run_check)


def _add_half_pixel_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--d3d9-half-pixel",
        action="store_true",
        help="emulate D3D9's pixel centres (half a pixel off GL's), to compare with XNA on D3D9",
    )


_JOBS_HELP = (
    "worker processes (default: one per core for a folder large enough to pay for them, "
    "else 1; 1 works in this process)"
)
_TIMEOUT_HELP = (
    "the seconds one file may take; a file still working then fails, the rest go on (default: 300)"
)


def _add_batch_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--jobs", type=_positive, metavar="N", help=f"with a folder: {_JOBS_HELP}")
    parser.add_argument(
        "--force", action="store_true", help="with a folder: redo every file, ignoring the cache"
    )
    parser.add_argument(
        "--timeout", type=_seconds, metavar="SECONDS", help=f"with a folder: {_TIMEOUT_HELP}"
    )


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (0 < value < math.inf):
        raise argparse.ArgumentTypeError(f"expected a number of seconds above 0, not {text!r}")
    return value


def _png_compression(text: str) -> int:
    from fxcompat.png import PNG_COMPRESSION_LEVELS

    if not (text.isascii() and text.isdigit() and int(text) in PNG_COMPRESSION_LEVELS):
        raise argparse.ArgumentTypeError(
            f"expected a whole number 0-9 (0: no compression, 9: the smallest file), not {text!r}"
        )
    return int(text)


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of 1 or more, not {text!r}")
    return value


# ---- what every compiling command shares --------------------------------------------------------


@record(frozen=True, slots=True)
class Reporter:
    # How a command reports: `policy` (from -W and --no-warnings) decides which warnings are
    # printed, dropped or made errors; `quiet` keeps informational lines off stdout.
    policy: WarningPolicy
    quiet: bool

    @classmethod
    def of(cls, args: argparse.Namespace) -> Reporter:
        actions = [*args.warning_actions, *(["ignore"] if args.no_warnings else [])]
        policy = WarningPolicy.parse(actions)
        if args.quiet:  # what would be printed is dropped; what -W makes an error stays one
            policy = policy.printing_nothing()
        return cls(policy, args.quiet)

    def warnings(self, diagnostics: Sequence[Diagnostic]) -> None:
        """Print the warnings that stay warnings, one line each as fxc prints them; raise the
        ones `-W error` made errors, so the command fails before it writes anything."""
        kept = self.policy.apply(d for d in diagnostics if d.severity is Severity.WARNING)
        errors = [d for d in kept if d.severity is Severity.ERROR]
        if errors:
            raise FxError(errors)
        for warning in kept:
            print(warning.render(snippet=False), file=sys.stderr)

    def say(self, text: str) -> None:
        if not self.quiet:
            print(text)

    def note(self, text: str) -> None:
        """What fxcompat filled in, on stderr beside the warnings (-q drops it); in plain
        ASCII arrows and dots where stderr's encoding has no ← or · (a Windows console)."""
        if self.quiet:
            return
        line = f"note: {text}"
        try:
            line.encode(sys.stderr.encoding or "utf-8")
        except (UnicodeEncodeError, LookupError):
            line = line.replace("←", "<-").replace("·", "*")
        print(line, file=sys.stderr)


def require_input(path: Path, what: str) -> None:
    """A path the command line names must exist, before anything else is read: `labs/`
    missing is said as such, not as a complaint about options that need a folder."""
    if not path.exists():
        kind = "folder" if str(path).endswith(("/", "\\")) else "file or folder"
        raise FxError.at(Code.OPTION, f"the {what} {str(path)!r} does not exist (no such {kind})")


def _folder_only(args: argparse.Namespace) -> None:
    """--jobs, --force and --timeout mean something only for a folder."""
    flags = [flag for flag in ("jobs", "force", "timeout") if getattr(args, flag)]
    if flags:
        shown = " and ".join(f"--{flag}" for flag in flags)
        verb = "applies" if len(flags) == 1 else "apply"
        what = f"{str(args.effect)!r} is a single file" if args.effect else "no folder is given"
        raise FxError.at(Code.OPTION, f"{shown} {verb} only to a folder; {what}")


def _run_folder(command: str, args: argparse.Namespace, reporter: Reporter) -> int:
    from fxcompat.batch import TIMEOUT, Options, run_folder

    if args.output is None:
        raise FxError.at(Code.OPTION, f"{command} of a folder needs -o OUT, the folder to write to")
    options = Options(
        defines=parse_defines(getattr(args, "defines", [])),
        include_dirs=tuple(getattr(args, "include_dirs", [])),
        include_root=getattr(args, "include_root", None),
        allow_outside=tuple(getattr(args, "allow_outside", [])),
        half_pixel_offset=args.d3d9_half_pixel,
        force=args.force,
        warnings=reporter.policy,
        timeout=args.timeout or TIMEOUT,
        png_compression=getattr(args, "png_compression", None),
    )
    return run_folder(command, args.effect, args.output, options, args.jobs, reporter.quiet)


def _compile(args: argparse.Namespace, reporter: Reporter) -> CompiledEffect:
    from fxcompat.compiler import compile_effect

    require_input(args.effect, "effect")
    compiled = compile_effect(
        args.effect,
        defines=parse_defines(args.defines),
        include_dirs=args.include_dirs,
        include_root=args.include_root,
        half_pixel_offset=getattr(args, "d3d9_half_pixel", False),
        all_variants=True,  # translate and inspect show every variant of a pass
    )
    reporter.warnings(compiled.warnings)
    return compiled


# ---- translate, inspect, check, compare, examples ---------------------------------------------


def run_translate(args: argparse.Namespace) -> int:
    from fxcompat.outputs import translation_files, write_translation

    reporter = Reporter.of(args)
    require_input(args.effect, "effect")
    if args.effect.is_dir():
        if args.stage != "glsl":
            raise FxError.at(Code.OPTION, "--stage prints one effect; give a .fx file with it")
        return _run_folder("translate", args, reporter)
    _folder_only(args)
    if args.stage != "glsl":
        print(_earlier_stage(args))
        return 0
    files = translation_files(_compile(args, reporter))
    if args.output is None:
        for name, text in files.items():
            print(f"// ===== {name}\n{text}")
        return 0
    for path in write_translation(args.output, files):
        reporter.say(str(path))
    return 0


def _earlier_stage(args: argparse.Namespace) -> str:
    from fxcompat import ast
    from fxcompat.parse import parse
    from fxcompat.preprocess import preprocess
    from fxcompat.typecheck import check

    defines = parse_defines(args.defines)
    pre = preprocess(
        args.effect,
        defines=defines,
        include_dirs=args.include_dirs,
        include_root=args.include_root,
    )
    if args.stage == "preprocess":
        return pre.text
    module = parse(pre)
    if args.stage == "parse":
        return ast.dump(module)
    return ast.dump(check(module).module)


def run_inspect(args: argparse.Namespace) -> int:
    import json

    from fxcompat.effect.report import describe, render_text

    compiled = _compile(args, Reporter.of(args))
    uses = pass_uses(compiled.translation)
    if args.json:
        data = {"file": str(args.effect), **describe(compiled.model, uses)}
        print(json.dumps(data, indent=2))
    else:
        print(render_text(compiled.model, uses, str(args.effect)), end="")
    return 0


def pass_uses(translation: Translation) -> dict[tuple[str, str], PassUse]:
    """What each translated pass reads, from its interface: the uniforms are the parameters it
    uses (what fxc's dead-code removal leaves), the samplers come with their textures. A pass
    with shader variants reads what any of them reads, and each variant is listed too."""
    from fxcompat.effect.report import PassUse, merge_uses

    uses: dict[tuple[str, str], list[PassUse]] = {}
    for p in translation.passes:
        use = PassUse(
            tuple(u.name for u in p.interface.uniforms),
            tuple((s.sampler, s.texture) for s in p.interface.samplers),
            p.variant.label if p.variant is not None else None,
        )
        uses.setdefault((p.technique, p.name), []).append(use)
    return {key: merge_uses(found) for key, found in uses.items()}


def run_check(args: argparse.Namespace) -> int:
    from fxcompat.batch import TIMEOUT
    from fxcompat.checking import run_check as check

    reporter = Reporter.of(args)
    for path in args.effects:
        require_input(path, "effect")
    defines = parse_defines(args.defines)
    return check(
        args.effects,
        defines,
        args.include_dirs,
        args.jobs,
        args.json,
        warnings=reporter.policy,
        quiet=reporter.quiet,
        include_root=args.include_root,
        timeout=args.timeout or TIMEOUT,
    )


def run_compare(args: argparse.Namespace) -> int:
    from fxcompat.compare import run_compare as compare

    return compare(args)


def run_examples(args: argparse.Namespace) -> int:
    from fxcompat.assets import copy_examples

    written = copy_examples(args.folder, overwrite=args.force)
    print(f"copied {len(written)} files into {args.folder}")
    print(f"next: cd {args.folder} && fxcompat render scenes/NormalMap.toml -o NormalMap.png")
    return 0


# ---- render ----------------------------------------------------------------------------------


def run_render(args: argparse.Namespace) -> int:
    from fxcompat.outputs import check_image_output, output_format, write_image
    from fxcompat.scene import compile_scene, draw_compiled
    from fxcompat.scene_paths import allowed_folders

    reporter = Reporter.of(args)
    allowed_folders(args.allow_outside)  # each must be a folder, said once, not per scene
    if args.effect is not None:
        require_input(args.effect, "effect, scene or folder")
        if args.effect.is_dir():
            _no_content_options(
                args, f"a folder of scene files: each scene in {str(args.effect)!r}"
            )
            _no_output_options(args)
            return _run_folder("render", args, reporter)
    _folder_only(args)
    check_image_output(args.output)  # a folder or a block device: said before the work
    timings: dict[str, float] = {}
    start = time.perf_counter()
    scene = _scene(args)
    fmt = output_format(scene.format, args.output)
    compiled = compile_scene(scene, half_pixel_offset=args.d3d9_half_pixel)
    reporter.warnings(compiled.warnings)
    timings.update(compiled.timings)
    chosen: list[Binding] = []
    if args.model is None and not (args.effect is not None and is_scene_file(args.effect)):
        scene = _chosen_model(scene, compiled, chosen)
    drawn = draw_compiled(scene, compiled, float32=fmt == "npy", bindings=chosen)
    timings.update(drawn.timings)
    reporter.warnings(drawn.warnings(compiled))
    mark = time.perf_counter()
    write_image(args.output, drawn.image, fmt, scene.png_compression)
    timings["write"] = time.perf_counter() - mark
    timings["total"] = time.perf_counter() - start
    bindings = drawn.bindings
    for binding in bindings:  # the model, the vertex inputs filled, then values and textures
        reporter.note(binding.text)
    if args.json:
        import json

        listed = [b.as_json() for b in bindings]
        print(json.dumps({"output": str(args.output), "bindings": listed}, ensure_ascii=False))
    else:
        reporter.say(str(args.output))
    if args.timings:  # on stderr beside --json, whose stdout is one JSON object
        for stage, seconds in timings.items():
            print(f"  {stage:<11} {seconds * 1000:8.1f} ms", file=sys.stderr if args.json else None)
    return 0


def _chosen_model(scene: Scene, compiled: CompiledEffect, bindings: list[Binding]) -> Scene:
    """`render FX` without --model: the preview rig's model (the particle cloud, the quad or
    the sphere); with --strict, the particle cloud for an effect writing PSIZE, else an error.
    The camera stays: the quad is chosen only for shaders that ignore it for positions, and a
    sky box's inverse view-projection or an eye position still wants one."""
    from fxcompat.preview import choose_model, model_binding
    from fxcompat.scene_file import Camera, Model

    if scene.strict:
        require_point_effect(
            any(p.interface.writes_point_size for p in compiled.translation.passes)
        )
        model, binding = "particles", model_binding("particles")
    else:
        model, binding = choose_model(compiled, scene.technique)
    bindings.append(binding)
    return replace(scene, models=(Model(model),), camera=scene.camera or Camera())


def is_scene_file(path: Path) -> bool:
    return path.suffix.lower() == ".toml"


def _scene(args: argparse.Namespace) -> Scene:
    from fxcompat.scene_file import load_scene

    if args.effect is None or not is_scene_file(args.effect):
        if args.allow_outside:
            raise FxError.at(
                Code.OPTION,
                "--allow-outside applies to a scene file or a folder of them: the paths a "
                "command line names are read wherever they are",
            )
        scene = scene_from_options(args)
    else:
        _no_content_options(args, f"a scene file: {str(args.effect)!r}")
        scene = load_scene(args.effect, allow_outside=args.allow_outside)
        scene = with_output_options(scene, args)
    return replace(scene, strict=True) if args.strict else scene


def _no_content_options(args: argparse.Namespace, what: str) -> None:
    flags = given(args, CONTENT_OPTIONS)
    if flags:
        raise FxError.at(
            Code.OPTION,
            f"{', '.join(flags)} cannot be used with {what} gives the models, values and "
            "effect options itself (the output options --size, --clear, --keep-alpha, "
            "--format, --renderer, --msaa and --png-compression may be given to override its "
            "[output])",
        )


def _no_output_options(args: argparse.Namespace) -> None:
    # --png-compression changes no pixel, only how every scene's PNG is written: it may apply.
    drawn = {dest: flag for dest, flag in OUTPUT_OPTIONS.items() if dest != "png_compression"}
    flags = given(args, {**drawn, "strict": "--strict", "json": "--json"})
    if flags:
        raise FxError.at(
            Code.OPTION,
            f"{', '.join(flags)} cannot be used with a folder of scene files: each scene's "
            "[output] says it (and the cache keys on it)",
        )


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
