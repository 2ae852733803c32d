"""Front-end benchmark: preprocess + parse + check + build the effect model, warm, in process,
for NormalMap.fx and the largest corpus file, beside glslangValidator's HLSL front end
(`glslangValidator -V -D`) on the same shader code in the
same run. The peer gets the code with the FX-only parts removed, which it cannot read, and
(being unable to stop after validating HLSL) also writes SPIR-V for the one entry point.

Prints a table; `make bench` runs it after the translation benchmark.
"""

from __future__ import annotations

import re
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

from fxcompat.diagnostics import DiagnosticSink  # noqa: E402
from fxcompat.effect import build  # noqa: E402
from fxcompat.parse import parse, warm  # noqa: E402
from fxcompat.preprocess import preprocess  # noqa: E402
from fxcompat.typecheck import check  # noqa: E402
from tests.corpus_layout import area_of, valid_cases  # noqa: E402

REPEATS = 30


def median_ms(run: Callable[[], object], repeats: int = REPEATS) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000


def front_end(path: Path) -> Callable[[], object]:
    include = [path.parent, *path.parents[:1]]

    def run() -> object:
        return build(check(parse(preprocess(path, include_dirs=include))), DiagnosticSink())

    return run


def largest_corpus_file() -> Path:
    def expanded(p: Path) -> int:
        return len(preprocess(p, include_dirs=[area_of(p)]).text)

    return max(valid_cases(), key=expanded)


def plain_hlsl(text: str) -> str:
    """Shader code without textures, sampler_state blocks and techniques (FX-only parts)."""
    text = re.sub(r"^\s*texture\w*\s+\w+\s*(:[^;]*)?;\s*$", "", text, flags=re.M | re.I)
    text = re.sub(r"\s*=\s*sampler_state\s*\{[^}]*\}", "", text)
    cut = re.search(r"^\s*technique", text, flags=re.M)
    return text[: cut.start()] if cut else text


def peer_ms(path: Path, entry: str, stage: str) -> float | None:
    """glslangValidator's front end on the plain HLSL of `path` (median of 7 runs)."""
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "shader.hlsl"
        source.write_text(
            plain_hlsl(preprocess(path, include_dirs=[path.parent, *path.parents[:1]]).text)
        )
        # glslang reads HLSL only while generating SPIR-V (-V); the output is thrown away.
        spirv = str(Path(tmp) / "shader.spv")
        command = [
            "glslangValidator",
            "-V",
            "-D",
            "-S",
            stage,
            "-e",
            entry,
            str(source),
            "-o",
            spirv,
        ]
        if subprocess.run(command, capture_output=True, check=False).returncode != 0:
            return None
        return median_ms(lambda: subprocess.run(command, capture_output=True, check=False), 7)


def main() -> None:
    warm()  # the parser as a process that parses many files has it (lark_cython's lexer)
    normal_map = ROOT / "effects" / "NormalMap.fx"
    largest = largest_corpus_file()
    rows = []
    for path in (normal_map, largest):
        ours = median_ms(front_end(path))
        model = front_end(path)()
        pixel = model.techniques[0].passes[0].pixel  # type: ignore[attr-defined]
        entry = pixel.entry if pixel else None
        peer = peer_ms(path, entry, "frag") if entry and shutil.which("glslangValidator") else None
        rows.append((path.relative_to(ROOT), ours, peer))
    print("| effect | fxcompat front end (warm) | glslangValidator -V -D (process) | ratio |")
    print("|---|---:|---:|---:|")
    for name, ours, peer in rows:
        peer_text = f"{peer:.1f} ms" if peer is not None else "cannot read it"
        ratio = f"{peer / ours:.1f}x" if peer is not None else "-"
        print(f"| `{name}` | {ours:.1f} ms | {peer_text} | {ratio} |")


if __name__ == "__main__":
    main()
