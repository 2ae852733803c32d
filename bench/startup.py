"""Start-up benchmark: fxcompat as a command, the way a student runs it, beside the peer pair.

Each command is a fresh process, as from a shell, with the `.pyc` files already written (one
untimed run first). Runs are paired: ours, then the peer's, alternating, so a busy moment of
the machine falls on both; the figures are medians of CPU time (user + system of the child,
from `getrusage(RUSAGE_CHILDREN)`) and wall time. The peer for `translate` is glslangValidator
+ spirv-cross doing both of NormalMap.fx's stages (four processes, on the HLSL with the effect
framework removed, as `bench/translate.py` gives it); for `check`, glslangValidator alone
compiling both stages (it checks HLSL only while generating SPIR-V). `--version` and `render`
have no peer: their goals are absolute (`--version` ≤ 0.1 s, the 512² sphere ≤ 0.6 s here).

`make bench` runs it; the table goes to stdout and to its section of `bench/report.md`.
"""

from __future__ import annotations

import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.report_sections import write_section  # noqa: E402
from tests.peer_translation import plain_hlsl  # noqa: E402

EFFECT = ROOT / "effects" / "NormalMap.fx"
ENTRIES = {"vert": "VertexShaderFunction", "frag": "PixelShaderFunction"}
PAIRS = 9
Commands = list[list[str]]


@dataclass(frozen=True)
class Cost:
    cpu: float  # seconds of user + system time of the processes
    wall: float  # seconds of wall clock


# A student's shell: Python writes and reads its `.pyc` files (a test runner's
# PYTHONDONTWRITEBYTECODE would make every run compile every module).
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def run(commands: Commands, cwd: Path) -> Cost:
    """Run `commands` one after another (each must succeed): their CPU and wall time."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    for command in commands:
        subprocess.run(command, cwd=cwd, check=True, capture_output=True, env=ENV)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return Cost(cpu, wall)


def fxcompat(*args: str) -> Commands:
    """The `fxcompat` console script of this venv, as a student types it (else `-m`)."""
    script = Path(sys.executable).parent / "fxcompat"
    if script.exists():
        return [[str(script), *args]]
    return [[sys.executable, "-m", "fxcompat", *args]]


def peer_translate(work: Path) -> Commands:
    source = work / "NormalMap.hlsl"
    commands: Commands = []
    for stage, entry in ENTRIES.items():
        spirv = work / f"{stage}.spv"
        commands.append(["glslangValidator", "-V", "-D", "-S", stage, "-e", entry, str(source),
                         "-o", str(spirv)])  # fmt: skip
        commands.append(["spirv-cross", "--version", "330", "--no-es", str(spirv),
                         "--output", str(work / f"{stage}.glsl")])  # fmt: skip
    return commands


def peer_check(work: Path) -> Commands:
    source = work / "NormalMap.hlsl"
    # glslang checks HLSL only while generating SPIR-V (-V): that is its cheapest check
    return [
        ["glslangValidator", "-V", "-D", "-S", stage, "-e", entry, str(source),
         "-o", str(work / f"check-{stage}.spv")]
        for stage, entry in ENTRIES.items()
    ]  # fmt: skip


def paired(ours: Commands, peer: Commands | None, cwd: Path) -> tuple[Cost, Cost | None]:
    """Medians over PAIRS alternating runs of `ours` and `peer` (after one untimed run each)."""
    run(ours, cwd)
    if peer is not None:
        run(peer, cwd)
    mine: list[Cost] = []
    theirs: list[Cost] = []
    for _ in range(PAIRS):
        mine.append(run(ours, cwd))
        if peer is not None:
            theirs.append(run(peer, cwd))
    return _median(mine), _median(theirs) if theirs else None


def _median(costs: list[Cost]) -> Cost:
    return Cost(statistics.median(c.cpu for c in costs), statistics.median(c.wall for c in costs))


def rows(work: Path) -> list[tuple[str, Cost, Cost | None, str]]:
    """(command, ours, the peer's or None, the goal) for each command measured."""
    (work / "NormalMap.hlsl").write_text(plain_hlsl(EFFECT.read_text(encoding="utf-8")))
    peers = shutil.which("glslangValidator") and shutil.which("spirv-cross")
    cases: list[tuple[str, Commands, Callable[[Path], Commands] | None, str]] = [
        ("translate NormalMap.fx -o OUT", fxcompat("translate", str(EFFECT), "-o",
         str(work / "out")), peer_translate, "≤ 2x the peer"),
        ("check NormalMap.fx", fxcompat("check", str(EFFECT)), peer_check, "—"),
        ("inspect NormalMap.fx", fxcompat("inspect", str(EFFECT)), None, "—"),
        ("--version", fxcompat("--version"), None, "≤ 0.1 s"),
        ("render NormalMap.fx, the 512² sphere", fxcompat("render", str(EFFECT), "--model",
         "sphere", "--size", "512x512", "-o", str(work / "sphere.png")), None, "≤ 0.6 s"),
    ]  # fmt: skip
    found = []
    for label, ours, peer, goal in cases:
        mine, theirs = paired(ours, peer(work) if peer and peers else None, ROOT)
        found.append((label, mine, theirs, goal))
    return found


def report(found: list[tuple[str, Cost, Cost | None, str]]) -> str:
    lines = [
        "# Start-up: one command, one process",
        "",
        f"Medians of {PAIRS} paired runs (fresh processes, `.pyc` present), CPU = user + system "
        "time. Peer: glslangValidator + spirv-cross on the same stages.",
        "",
        "| command | ours CPU s | ours wall s | peer CPU s | peer wall s | CPU ratio | goal |",
        "|---|---:|---:|---:|---:|---:|---|",
    ]
    for label, mine, theirs, goal in found:
        if theirs is None:
            peer = "| — | — | — "
        else:
            peer = f"| {theirs.cpu:.3f} | {theirs.wall:.3f} | {mine.cpu / theirs.cpu:.1f}x "
        lines.append(f"| {label} | {mine.cpu:.3f} | {mine.wall:.3f} {peer}| {goal} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        text = report(rows(Path(tmp)))
    print(text, end="")
    write_section("bench/startup.py", text)


if __name__ == "__main__":
    main()
