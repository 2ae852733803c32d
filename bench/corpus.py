"""Corpus benchmark: translate every valid corpus effect (all passes, GLSL 330) in process and
report files per second, warm (parser tables loaded, second pass over the corpus) and cold (the
first pass, in a fresh process, as `fxcompat translate` would see it).

`make bench` runs it after the translation benchmark.
"""

from __future__ import annotations

import re
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fxcompat.compiler import compile_effect  # noqa: E402
from fxcompat.preprocess import preprocess  # noqa: E402
from tests.corpus_layout import area_of, valid_cases  # noqa: E402

ROUNDS = 5


def corpus_seconds(cases: list[Path]) -> float:
    """Seconds to compile every case once."""
    start = time.perf_counter()
    for path in cases:
        compile_effect(path, include_dirs=[area_of(path)])
    return time.perf_counter() - start


def effects_with_techniques() -> list[Path]:
    """The valid cases that are whole effects (the rest are headers and declaration-only
    files, which have nothing to translate)."""
    cases = []
    for path in valid_cases():
        text = preprocess(path, include_dirs=[area_of(path)]).text
        if re.search(r"^\s*technique", text, flags=re.M | re.I):
            cases.append(path)
    return cases


def main() -> None:
    cases = effects_with_techniques()
    cold = corpus_seconds(cases)
    warm = statistics.median(corpus_seconds(cases) for _ in range(ROUNDS))
    passes = sum(
        len(t.passes)
        for path in cases
        for t in compile_effect(path, include_dirs=[area_of(path)]).model.techniques
    )
    print(f"corpus: {len(cases)} effects, {passes} passes, preprocess → GLSL 330 in process")
    print("| run | seconds | effects per second |\n|---|---:|---:|")
    print(f"| first pass (cold) | {cold:.2f} | {len(cases) / cold:.0f} |")
    print(f"| warm (median of {ROUNDS}) | {warm:.2f} | {len(cases) / warm:.0f} |")


if __name__ == "__main__":
    main()
