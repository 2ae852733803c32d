"""Batch benchmark: `fxcompat translate DIR -o OUT` over a folder of effects, in files per
second, with --jobs 1 and --jobs 2, cold (an empty OUT) and cached (OUT from the run before,
nothing changed).

Three folders, copied into a temporary directory: the course folder of tests/test_batch.py
(four corpus areas with their headers, valid and invalid cases), the whole corpus, and five
copies of the corpus (a large course: the pool's start-up weighs less there). Each run is
the command as a user types it, in a fresh process; the table gives the command's wall time
(Python's start-up and imports included) and the batch's own time from summary.json. The
median of ROUNDS runs each. `make bench` runs it.
"""

from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.corpus_layout import CORPUS  # noqa: E402

COURSE_AREAS = ("technique", "basiceffect", "preprocess", "invalid")  # as tests/test_batch.py
ROUNDS = 5
LARGE_COPIES = 5


def translate(folder: Path, out: Path, jobs: int) -> tuple[float, float]:
    """Wall seconds of one `fxcompat translate folder -o out --jobs N`, and the batch's own."""
    command = [sys.executable, "-m", "fxcompat", "translate", str(folder), "-o", str(out)]
    start = time.perf_counter()
    subprocess.run(
        [*command, "--jobs", str(jobs)],
        stdout=subprocess.DEVNULL,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        check=False,  # the folder has broken files on purpose: exit status 1
        timeout=600,
    )
    wall = time.perf_counter() - start
    return wall, float(json.loads((out / "summary.json").read_text())["seconds"])


def measure(folder: Path, scratch: Path, jobs: int) -> dict[str, tuple[float, float]]:
    """Median (wall, batch) seconds, cold and cached."""
    cold, cached = [], []
    for _ in range(ROUNDS):
        out = scratch / f"out-{jobs}"
        shutil.rmtree(out, ignore_errors=True)
        cold.append(translate(folder, out, jobs))
        cached.append(translate(folder, out, jobs))
    return {
        "cold": (statistics.median(w for w, _ in cold), statistics.median(b for _, b in cold)),
        "cached": (
            statistics.median(w for w, _ in cached),
            statistics.median(b for _, b in cached),
        ),
    }


def main() -> None:
    with tempfile.TemporaryDirectory() as temporary:
        scratch = Path(temporary)
        course = scratch / "course"
        for area in COURSE_AREAS:
            shutil.copytree(CORPUS / area, course / area)
        corpus = Path(shutil.copytree(CORPUS, scratch / "corpus"))
        large = scratch / "large"
        for copy in range(LARGE_COPIES):
            shutil.copytree(CORPUS, large / f"copy{copy + 1}")
        print(f"fxcompat translate DIR -o OUT, {os.cpu_count()} cores, median of {ROUNDS}")
        print("| folder | jobs | run | command: s | files/s | batch: s | files/s |")
        print("|---|---:|---|---:|---:|---:|---:|")
        folders = (("course", course), ("corpus", corpus), (f"corpus x{LARGE_COPIES}", large))
        for name, folder in folders:
            count = sum(1 for _ in folder.rglob("*.fx"))
            for jobs in (1, 2):
                for run, (wall, batch) in measure(folder, scratch, jobs).items():
                    print(
                        f"| {name} ({count} effects) | {jobs} | {run} | {wall:.2f} | "
                        f"{count / wall:.0f} | {batch:.2f} | {count / batch:.0f} |"
                    )


if __name__ == "__main__":
    main()
