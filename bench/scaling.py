"""Scaling benchmark: how each stage's time grows with its input, as a fitted exponent.

For each series the time is measured at sizes growing by a constant factor, and the exponent
is the slope of log(time) against log(size) by least squares: 1 is linear, 2 quadratic. The
report flags a series whose exponent is above 1.1 (`LINEAR`), since every stage here should be
linear in its input. Series:

- the front end (preprocess, parse, check, translate, in process) against the number of
  functions in a call chain, statements in a block, terms in one expression and nested blocks
  (N up to 10,000);
- the preprocessor against the number of macros (up to 20,000, each mentioned four times);
- tangent frames, XNA's and MikkTSpace's, against triangles (up to 4M);
- a render against the image size and the mesh's triangles (`bench/runtime.py`);
- a batch, `fxcompat translate DIR -o OUT` as a command, against the number of files (50, 200,
  800) with `--jobs 1`, `--jobs 2` and the default: files per second, and whether the default
  is ever slower than one job.

`make bench` runs it; the tables go to stdout and to its section of `bench/report.md`.
"""

from __future__ import annotations

import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.report_sections import write_section  # noqa: E402
from fxcompat.batch import default_jobs  # noqa: E402

LINEAR = 1.1  # the highest exponent a series may fit and count as linear
BATCH_FILES = (50, 200, 800)
BATCH_ROUNDS = 3
REALWORLD = ROOT / "tests" / "corpus" / "realworld"
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}

Series = list[tuple[float, float]]  # (size, seconds)


def exponent(points: Series) -> float:
    """The least-squares slope of log(seconds) against log(size)."""
    xs = [math.log(size) for size, _ in points]
    ys = [math.log(max(seconds, 1e-9)) for _, seconds in points]
    mean_x, mean_y = statistics.fmean(xs), statistics.fmean(ys)
    spread = sum((x - mean_x) ** 2 for x in xs)
    return sum((x - mean_x) * (y - mean_y) for x, y in zip(xs, ys, strict=True)) / spread


def series_table(title: str, unit: str, named: dict[str, Series]) -> list[str]:
    """A markdown table of several series over the same sizes, with each one's exponent."""
    sizes = [size for size, _ in max(named.values(), key=len)]
    lines = [
        f"### {title}",
        "",
        "| series | " + " | ".join(f"{size:,.0f} {unit}" for size in sizes) + " | exponent |",
        "|---|" + "---:|" * (len(sizes) + 1),
    ]
    for name, points in named.items():
        measured = dict(points)
        times = " | ".join(
            f"{measured[size] * 1000:.1f} ms" if size in measured else "refused" for size in sizes
        )
        if len(points) < 2:
            lines.append(f"| {name} | {times} | — |")
            continue
        fit = exponent(points)
        flag = "" if fit <= LINEAR else " ⚠ above 1.1"
        lines.append(f"| {name} | {times} | {fit:.2f}{flag} |")
    return [*lines, ""]


# ---- batches: the command over folders of 50, 200 and 800 effects


def standalone_effects() -> list[Path]:
    """The real-world corpus's effects that include nothing (a copy of one stands alone)."""
    found = []
    for path in sorted(REALWORLD.rglob("*.fx")):
        if "#include" not in path.read_text(encoding="utf-8", errors="replace"):
            found.append(path)
    return found


def course_folder(folder: Path, files: int, effects: Sequence[Path]) -> None:
    """`files` effects under `folder`, the corpus's in turn, each copy in a folder of its own
    round (`round3/toon.fx`), as a course's submissions folder holds them."""
    for index in range(files):
        source = effects[index % len(effects)]
        target = folder / f"round{index // len(effects) + 1}" / source.name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)


def translate_folder(folder: Path, out: Path, jobs: int | None) -> float:
    """Wall seconds of one cold `fxcompat translate folder -o out [--jobs N]`."""
    shutil.rmtree(out, ignore_errors=True)
    command = [sys.executable, "-m", "fxcompat", "translate", str(folder), "-o", str(out)]
    if jobs is not None:
        command += ["--jobs", str(jobs)]
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, env=ENV, check=False, timeout=1800)
    return time.perf_counter() - start


def batch_rows(scratch: Path) -> list[str]:
    effects = standalone_effects()
    lines = [
        "### A batch against its files: `fxcompat translate DIR -o OUT`",
        "",
        f"Cold runs (an empty OUT), the command's wall time, median of {BATCH_ROUNDS}; "
        "the default is `default_jobs`' choice for that many files.",
        "",
        "| files | --jobs 1 s | --jobs 2 s | default (jobs) s | 2 jobs vs 1 | default vs 1 |",
        "|---:|---:|---:|---:|---:|---:|",
    ]
    for files in BATCH_FILES:
        folder = scratch / f"course-{files}"
        course_folder(folder, files, effects)
        out = scratch / "out"
        times: dict[str, list[float]] = {"1": [], "2": [], "default": []}
        for _ in range(BATCH_ROUNDS):  # interleaved, so a busy moment falls on all three
            times["1"].append(translate_folder(folder, out, 1))
            times["2"].append(translate_folder(folder, out, 2))
            times["default"].append(translate_folder(folder, out, None))
        one, two, chosen = (statistics.median(times[k]) for k in ("1", "2", "default"))
        jobs = default_jobs("translate", files)
        lines.append(
            f"| {files} | {one:.2f} | {two:.2f} | {chosen:.2f} ({jobs}) | {one / two:.2f}x | "
            f"{one / chosen:.2f}x |"
        )
    return [*lines, ""]


# ---- the front end, the preprocessor and tangent frames, in process

FRONT_END_COUNTS = (625, 1_250, 2_500, 5_000, 10_000)
_PIXEL_SHADER = "float4 PS(float2 uv : TEXCOORD0) : COLOR0 {{ {body} }}\n"
_TECHNIQUE = "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n"


def front_end_source(kind: str, n: int) -> str:
    """An effect with `n` of one thing: chained functions, statements, terms, nested blocks."""
    if kind == "functions":
        chain = ["float f0(float x) { return x; }"]
        chain += [f"float f{i}(float x) {{ return f{i - 1}(x) + 1; }}" for i in range(1, n)]
        body = f"return f{n - 1}(uv.x);"
        return "\n".join(chain) + "\n" + _PIXEL_SHADER.format(body=body) + _TECHNIQUE
    if kind == "statements":
        body = "float c = 0; " + " ".join(f"c += uv.x * {i}.0;" for i in range(n)) + " return c;"
    elif kind == "terms":
        body = "return " + " + ".join(f"uv.x * {i}.0" for i in range(n)) + ";"
    else:  # blocks
        body = "float c = 0; " + "{ " * n + "c += 1.0; " + "} " * n + "return c;"
    return _PIXEL_SHADER.format(body=body) + _TECHNIQUE


def front_end_scaling(kind: str, counts: Sequence[int]) -> Series:
    """CPU seconds of preprocess, parse, check and translate (`compile_effect`) per count, up
    to the first count that is refused (an input limit, printed)."""
    from fxcompat.compiler import compile_effect
    from fxcompat.diagnostics import FxError
    from fxcompat.source import SourceFile

    found = []
    compile_effect(SourceFile("warm.fx", front_end_source(kind, 10)))
    for n in counts:
        source = SourceFile(f"{kind}-{n}.fx", front_end_source(kind, n))
        start = time.process_time()
        try:
            compile_effect(source)
        except FxError as exc:
            print(f"{kind} x {n}: refused: {exc.diagnostics[0].message}", file=sys.stderr)
            break
        found.append((float(n), time.process_time() - start))
    return found


def preprocessor_scaling(macros: Sequence[int]) -> Series:
    """CPU seconds to preprocess a file defining N macros, each mentioned four times."""
    from fxcompat.preprocess import preprocess
    from fxcompat.source import SourceFile

    found = []
    for n in macros:
        lines = [f"#define M{i} ({i} + 1)" for i in range(n)]
        lines += [f"float v{i} = M{i} + M{i} * M{i} - M{(i * 7) % n};" for i in range(n)]
        source = SourceFile(f"macros-{n}.fx", "\n".join(lines) + "\n")
        start = time.process_time()
        preprocess(source)
        found.append((float(n), time.process_time() - start))
    return found


def tangent_scaling(triangles: Sequence[int], mode: str) -> Series:
    """CPU seconds of `tangent_frames` on a torus of about N triangles."""
    from fxcompat.content import tangent_frames, torus

    found = []
    for n in triangles:
        segments = max(8, round(math.sqrt(n)))  # segments x segments/2 quads, 2 triangles each
        mesh = torus(segments=segments, rings=segments // 2)
        start = time.process_time()
        tangent_frames(mesh.positions, mesh.normals, mesh.uvs, mesh.faces, mode=mode)
        found.append((float(len(mesh.faces)), time.process_time() - start))
    return found


def stage_tables() -> list[str]:
    from bench.runtime import render_scaling

    lines: list[str] = []
    kinds = ("functions", "statements", "terms", "blocks")
    front = {kind: front_end_scaling(kind, FRONT_END_COUNTS) for kind in kinds}
    lines += series_table("The front end against its input (in process, CPU)", "", front)
    macros = preprocessor_scaling([1_250, 2_500, 5_000, 10_000, 20_000])
    lines += series_table("The preprocessor against its macros (CPU)", "", {"macros": macros})
    counts = [250_000, 500_000, 1_000_000, 2_000_000, 4_000_000]
    both = {mode: tangent_scaling(counts, mode) for mode in ("xna", "mikktspace")}
    lines += series_table("Tangent frames against triangles (CPU)", "", both)
    lines += _render_tables(render_scaling)
    return lines


def _render_tables(render_scaling: Callable[..., list[tuple[int, int, float]]]) -> list[str]:
    from bench.runtime import SCALING_SIZES, SCALING_SPHERES

    by_size = render_scaling(sizes=SCALING_SIZES, meshes=SCALING_SPHERES[1:2])
    pixels = {"pixels": [(float(size * size), seconds) for size, _, seconds in by_size]}
    by_mesh = render_scaling(sizes=(512,), meshes=SCALING_SPHERES)
    by_triangles = [(float(triangles), seconds) for _, triangles, seconds in by_mesh]
    return [
        *series_table("A render against its pixels (a 3,968-triangle sphere)", "px", pixels),
        *series_table("A render against its mesh (512²)", "tris", {"triangles": by_triangles}),
    ]


def main() -> None:
    lines = ["# Scaling: each stage's time against its input", ""]
    lines += stage_tables()
    with tempfile.TemporaryDirectory() as temporary:
        lines += batch_rows(Path(temporary))
    text = "\n".join(lines)
    print(text, end="")
    write_section("bench/scaling.py", text)


if __name__ == "__main__":
    main()
