"""Translation benchmark: fxcompat vs glslangValidator + SPIRV-Cross on the lecture's effect.

Both translate NormalMap.fx's two entry points to GLSL 330, measured in this one run on this
machine, and the output of each is compiled and linked by the OpenGL driver. The peer cannot
read an effect file (it stops at `texture2D ColorMap;`), so it gets the HLSL with the FX-only
parts removed, as MonoGame's tool does before calling its compiler. Writes `bench/report.md`
and prints the same table.

Run with `make bench` (it installs spirv-cross when missing).
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fxcompat.compiler import compile_effect  # noqa: E402
from fxcompat.runtime import renderer_name, shared_context  # noqa: E402
from tests.peer_translation import plain_hlsl  # noqa: E402

EFFECT = ROOT / "effects" / "NormalMap.fx"
ENTRIES = {"vert": "VertexShaderFunction", "frag": "PixelShaderFunction"}
REPEATS = 15


def median_seconds(run: Callable[[], object], repeats: int = REPEATS) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def ours_in_process() -> dict[str, str]:
    p = compile_effect(EFFECT).translation.passes[0]
    return {"vert": p.vertex, "frag": p.fragment}


def ours_as_command() -> None:
    subprocess.run([sys.executable, "-m", "fxcompat", "translate", str(EFFECT)],
                   check=True, capture_output=True, cwd=ROOT)  # fmt: skip


def peer(work: Path) -> dict[str, str]:
    source = work / "NormalMap.hlsl"
    source.write_text(plain_hlsl(EFFECT.read_text(encoding="utf-8")))
    out = {}
    for stage, entry in ENTRIES.items():
        spirv = work / f"{stage}.spv"
        subprocess.run(["glslangValidator", "-V", "-D", "-S", stage, "-e", entry, str(source),
                        "-o", str(spirv)], check=True, capture_output=True)  # fmt: skip
        glsl = subprocess.run(["spirv-cross", str(spirv), "--version", "330", "--no-es"],
                              check=True, capture_output=True, text=True)  # fmt: skip
        out[stage] = glsl.stdout
    return out


def driver_verdict(shaders: dict[str, str]) -> str:
    ctx = shared_context()
    try:
        program = ctx.program(vertex_shader=shaders["vert"], fragment_shader=shaders["frag"])
    except Exception as exc:  # the driver's compile/link error text
        first = next((line for line in str(exc).splitlines() if "error" in line.lower()), str(exc))
        return f"rejected: {first.strip()[:90]}"
    program.release()
    return "compiles and links"


def main() -> None:
    missing = [tool for tool in ("glslangValidator", "spirv-cross") if shutil.which(tool) is None]
    if missing:
        sys.exit(f"missing peer tools: {', '.join(missing)} (make bench installs them)")
    start = time.perf_counter()
    ours = ours_in_process()
    ours_cold = time.perf_counter() - start
    ours_warm = median_seconds(ours_in_process)
    ours_command = median_seconds(ours_as_command, 5)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        theirs = peer(work)
        peer_time = median_seconds(lambda: peer(work), 5)
    rows = [
        ("fxcompat, in process (warm)", ours_warm, driver_verdict(ours)),
        ("fxcompat, in process (first call)", ours_cold, ""),
        ("fxcompat, `fxcompat translate` command", ours_command, ""),
        ("glslangValidator + spirv-cross (4 processes)", peer_time, driver_verdict(theirs)),
    ]
    lines = [
        "# Translation benchmark",
        "",
        f"Input: `effects/NormalMap.fx`, both entry points to GLSL 330. "
        f"Driver: {renderer_name(shared_context())}. "
        f"Median of {REPEATS} (in process) or 5 (commands) runs.",
        "",
        "| translator | time per effect | GLSL in the driver |",
        "|---|---:|---|",
        *(f"| {name} | {seconds * 1000:.1f} ms | {verdict} |" for name, seconds, verdict in rows),
        "",
        f"Ratios measured in this run: peer / fxcompat in process = {peer_time / ours_warm:.1f}x; "
        f"peer / fxcompat command = {peer_time / ours_command:.2f}x.",
        "",
        "The peer needed the effect stripped of its FX parts first; fxcompat reads it unchanged.",
    ]
    report = "\n".join(lines) + "\n"
    (ROOT / "bench" / "report.md").write_text(report, encoding="utf-8")
    print(report)


if __name__ == "__main__":
    main()
