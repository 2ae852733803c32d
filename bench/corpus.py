"""Corpus benchmark: translate every corpus effect that compiles (all passes, GLSL 330) in
process and report files per second, warm (parser tables loaded, second pass over the corpus)
and cold (the first pass, in a fresh process, as `fxcompat translate` would see it); then the
real-world corpus's rate (`tests/corpus/realworld/`): how many of its effects translate and
link, and how many of its shots draw a meaningful image and agree with the reference renderer,
with what stops the others, by form.

`make bench` runs it after the translation benchmark. The real-world figures go to stdout and
to their own section of `bench/report.md` (between marker comments, replaced on each run).
"""

from __future__ import annotations

import re
import statistics
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.report_sections import write_section  # noqa: E402
from fxcompat.compiler import compile_effect  # noqa: E402
from fxcompat.diagnostics import FxError  # noqa: E402
from fxcompat.preprocess import preprocess  # noqa: E402
from tests import realworld as rw  # noqa: E402
from tests.corpus_layout import area_of, valid_cases  # noqa: E402
from tests.realworld_cases import EFFECTS  # noqa: E402

ROUNDS = 5


def corpus_seconds(cases: list[Path]) -> float:
    """Seconds to compile every case once."""
    start = time.perf_counter()
    for path in cases:
        compile_effect(path, include_dirs=[area_of(path)])
    return time.perf_counter() - start


def effects_with_techniques() -> tuple[list[Path], int]:
    """The valid cases that are whole effects and compile (headers and declaration-only files
    have nothing to translate), and how many whole effects fxcompat refuses today."""
    cases, refused = [], 0
    for path in valid_cases():
        try:
            text = preprocess(path, include_dirs=[area_of(path)]).text
            if re.search(r"^\s*technique", text, flags=re.M | re.I):
                compile_effect(path, include_dirs=[area_of(path)])
                cases.append(path)
        except FxError:
            refused += 1
    return cases, refused


def speed() -> None:
    cases, refused = effects_with_techniques()
    cold = corpus_seconds(cases)
    warm = statistics.median(corpus_seconds(cases) for _ in range(ROUNDS))
    passes = sum(
        len(t.passes)
        for path in cases
        for t in compile_effect(path, include_dirs=[area_of(path)]).model.techniques
    )
    print(f"corpus: {len(cases)} effects, {passes} passes, preprocess → GLSL 330 in process")
    print(f"({refused} real-world effects that fxcompat refuses today are left out)")
    print("| run | seconds | effects per second |\n|---|---:|---:|")
    print(f"| first pass (cold) | {cold:.2f} | {len(cases) / cold:.0f} |")
    print(f"| warm (median of {ROUNDS}) | {warm:.2f} | {len(cases) / warm:.0f} |")


# ---- the real-world rate --------------------------------------------------------------------


def outcomes(ctx: Any) -> dict[str, dict[str, str | None]]:
    """Each stage's outcome (None, or why not) for every effect (translate, link, keyed by
    path) and every shot (render, reference, keyed `path:technique`), as the tests see them."""
    found: dict[str, dict[str, str | None]] = {s: {} for s in rw.STAGES[3:]}
    no_gl = "no GL context"
    for effect in EFFECTS:
        translated = rw.translate_outcome(effect)
        found["translate"][effect.path] = translated
        found["link"][effect.path] = no_gl if ctx is None else translated or rw.link_outcome(effect)
        for shot in effect.shots:
            key = f"{effect.path}:{shot.technique}"
            drawn = no_gl if ctx is None else translated or rw.render_outcome(effect, shot, ctx)
            found["render"][key] = drawn
            found["reference"][key] = drawn or rw.reference_outcome(effect, shot, ctx)
    return found


def forms(found: dict[str, dict[str, str | None]]) -> Counter[str]:
    """What stops each effect (at translate or link) or shot (at render or reference): the
    table's refusal when it stands, else the outcome itself."""
    stopped: Counter[str] = Counter()
    for effect in EFFECTS:
        early = found["link"][effect.path]
        if early is not None:
            refusal = effect.refusal
            stopped[f"{refusal.stage}: {refusal.form}" if refusal else f"new: {early}"] += 1
            continue
        for shot in effect.shots:
            key = f"{effect.path}:{shot.technique}"
            late = found["render"][key] or found["reference"][key]
            if late is not None:
                refusal = shot.refusal
                stopped[f"{refusal.stage}: {refusal.form}" if refusal else f"new: {late}"] += 1
    return stopped


def rate_report(found: dict[str, dict[str, str | None]], driver: str) -> str:
    rows = [
        ("translate (every technique and pass to GLSL 330)", "translate", "effects"),
        ("link (each pass's GLSL in the driver)", "link", "effects"),
        ("render (a meaningful image on the shot's model)", "render", "shots"),
        ("agree with the reference renderer", "reference", "shots"),
    ]
    lines = [
        "# The real-world corpus",
        "",
        f"`tests/corpus/realworld/`: {len(EFFECTS)} effects, {len(found['render'])} shots "
        f"(a technique drawn on a model). GL driver: {driver}.",
        "",
        "| stage | passed | of | rate |",
        "|---|---:|---:|---:|",
    ]
    for label, stage, unit in rows:
        results = found[stage].values()
        passed = sum(outcome is None for outcome in results)
        lines.append(
            f"| {label} | {passed} | {len(results)} {unit} | {passed / len(results):.0%} |"
        )
    lines += ["", "What stops the rest, by form:", "", "| stage: form | stopped |", "|---|---:|"]
    lines += [f"| {form} | {count} |" for form, count in forms(found).most_common()]
    return "\n".join(lines) + "\n"


def realworld_rate() -> None:
    from fxcompat.runtime import renderer_name, shared_context

    try:
        ctx = shared_context()
        driver = renderer_name(ctx)
    except FxError as exc:
        ctx, driver = None, f"none ({exc.diagnostics[0].message}); nothing was linked or drawn"
    report = rate_report(outcomes(ctx), driver)
    print("\n" + report, end="")
    write_section("bench/corpus.py", report)


# ---- dropped in: no options at all ----------------------------------------------------------

DROP_IN_SIZE = "256x256"


def drop_in(effect: Path, out: Path, *extra: str) -> tuple[bool, str | None]:
    """`fxcompat render EFFECT -o OUT [EXTRA]` in process, as a student drops a file in:
    (whether the image is `diagnose.meaningful`, the first E0004 cause said, if any)."""
    import contextlib
    import io

    import numpy as np
    from PIL import Image

    from fxcompat.cli import main
    from fxcompat.diagnose import meaningful

    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        status = main(["render", str(effect), "--size", DROP_IN_SIZE, "-o", str(out), *extra])
    said = [line for line in err.getvalue().splitlines() if "E0004" in line]
    if status != 0:
        return False, "refused: " + (err.getvalue().strip().splitlines() or ["?"])[0]
    with Image.open(out) as image:
        rgba = np.asarray(image.convert("RGBA"))
    return meaningful(rgba, (100 / 255, 149 / 255, 237 / 255, 1.0)), (said or [None])[0]


def drop_in_report() -> str:
    """How many real-world effects render meaningfully with no options (the preview rig),
    and with `--strict --model sphere` (the rig off, as before it): the rate, and for the
    strict renders how many blank ones were explained (an E0004 cause said)."""
    import tempfile

    files = sorted({e.file for e in EFFECTS})
    rig = strict = explained = blank = refused = 0
    missed: list[str] = []
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "drop-in.png"
        for file in files:
            drawn, _ = drop_in(file, out)
            rig += drawn
            if not drawn:
                missed.append(file.relative_to(rw.REALWORLD).as_posix())
            drawn, cause = drop_in(file, out, "--strict", "--model", "sphere")
            strict += drawn
            if not drawn:
                blank += 1
                refused += cause is not None and cause.startswith("refused: ")
                explained += cause is not None and not cause.startswith("refused: ")
    n = len(files)
    lines = [
        "# Dropped in",
        "",
        f"Every real-world effect ({n}) rendered with `fxcompat render FX -o OUT.png --size "
        f"{DROP_IN_SIZE}` and nothing else, scored as `diagnose.meaningful` (≥ 1 % of the "
        "pixels covered, ≥ 8 colours):",
        "",
        "| run | meaningful | of | rate |",
        "|---|---:|---:|---:|",
        f"| no options (the preview rig) | {rig} | {n} | {rig / n:.0%} |",
        f"| `--strict --model sphere` (no rig) | {strict} | {n} | {strict / n:.0%} |",
        "",
        f"Of the {blank} strict renders that are not meaningful, {refused} were refused with a "
        f"located error (a vertex input the sphere lacks), {explained} were written with an "
        f"E0004 cause, and {blank - refused - explained} with none.",
    ]
    if missed:
        lines += ["", "Not meaningful with the rig: " + ", ".join(f"`{m}`" for m in missed)]
    return "\n".join(lines) + "\n"


def drop_in_rate() -> None:
    report = drop_in_report()
    print("\n" + report, end="")
    write_section("bench/corpus.py:drop-in", report)


if __name__ == "__main__":
    speed()
    realworld_rate()
    drop_in_rate()
