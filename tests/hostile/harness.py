"""Running fxcompat as an auto-grader would on hostile input: in a child process with a time
limit and an address-space limit, and checking what a grader relies on afterwards.

`run_fxcompat(args, cwd)` runs `python -m fxcompat ARGS` in `cwd` under `resource.setrlimit`
(RLIMIT_AS, 2 GiB by default) and a wall-clock limit, and returns a `Run`: exit status,
stdout, stderr, whether it was killed for time. `handled(run)` is the bar every hostile case
meets: it ended in time, with exit status 1 or 2 (or 0 where the input is fine), and without a
Python traceback. `located(run)` checks that stderr names a place: `FILE(LINE,COL): error`.
`digests(folder)` and `unchanged(before, folder)` tell whether any file was lost or rewritten.
"""

from __future__ import annotations

import hashlib
import os
import re
import resource
import subprocess
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from tests.conftest import ROOT

MEMORY_LIMIT = 2 << 30  # bytes of address space a case may map
TIME_LIMIT = 60.0  # seconds of wall clock a case may take on a busy two-core machine
PYTHON_WARNING = re.compile(r"^\S+:\d+: [A-Za-z]*Warning: .*$", re.M)
LOCATED = re.compile(r"^.+\(\d+,\d+\): error [A-Z]\d{4}: ", re.M)


@dataclass(frozen=True)
class Run:
    # One child run: its exit status (None when it was killed for time), its output.
    status: int | None
    stdout: str
    stderr: str

    @property
    def timed_out(self) -> bool:
        return self.status is None


def _limits(memory: int) -> None:
    resource.setrlimit(resource.RLIMIT_AS, (memory, memory))


def run_fxcompat(
    args: Sequence[str],
    cwd: Path,
    *,
    timeout: float = TIME_LIMIT,
    memory: int = MEMORY_LIMIT,
    stdin: str | None = None,
) -> Run:
    """`python -m fxcompat ARGS` in `cwd`, as a grader runs it, within the limits."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "default"}
    try:
        done = subprocess.run(
            [sys.executable, "-m", "fxcompat", *args],
            cwd=cwd,
            env=env,
            input=stdin,
            capture_output=True,
            text=True,
            errors="replace",
            timeout=timeout,
            preexec_fn=lambda: _limits(memory),
            check=False,
        )
    except subprocess.TimeoutExpired as exc:
        out = exc.stdout.decode("utf-8", "replace") if isinstance(exc.stdout, bytes) else ""
        err = exc.stderr.decode("utf-8", "replace") if isinstance(exc.stderr, bytes) else ""
        return Run(None, out, err)
    return Run(done.returncode, done.stdout, done.stderr)


def handled(run: Run, *, ok: Sequence[int] = (1,)) -> None:
    """Fail unless the run ended in time, with one of the exit statuses `ok`, and no
    traceback (nor a MemoryError or RecursionError in words) reached the user."""
    assert not run.timed_out, f"still running after the time limit:\n{run.stderr[-2000:]}"
    for sign in ("Traceback (most recent call last)", "MemoryError", "RecursionError"):
        assert sign not in run.stderr, run.stderr[-4000:]
    # Python's own warnings (the child runs with PYTHONWARNINGS=default) name internal files
    # and say nothing to a student: fxcompat's warnings are its located diagnostics.
    leaked = PYTHON_WARNING.search(run.stderr)
    assert leaked is None, f"a Python warning reached the user: {leaked.group(0)}"
    assert run.status in ok, f"exit status {run.status}, not {tuple(ok)}:\n{run.stderr[-2000:]}"


def located(run: Run) -> None:
    """Fail unless stderr has a located error line, fxc style: FILE(LINE,COL): error CODE: ..."""
    assert LOCATED.search(run.stderr), f"no located error in:\n{run.stderr[-2000:]}"


def digests(folder: Path) -> dict[str, str]:
    """Every regular file under `folder` (not following links) by relative path: its SHA-256."""
    found: dict[str, str] = {}
    for path in sorted(folder.rglob("*")):
        if path.is_file() and not path.is_symlink():
            found[path.relative_to(folder).as_posix()] = hashlib.sha256(
                path.read_bytes()
            ).hexdigest()
    return found


def unchanged(before: dict[str, str], folder: Path, *, allow_new: bool = True) -> None:
    """Fail when a file of `before` is gone from `folder` or its bytes changed."""
    after = digests(folder)
    lost = [name for name in before if name not in after]
    changed = [name for name in before if name in after and after[name] != before[name]]
    assert not lost and not changed, f"lost {lost}, rewritten {changed}"
    if not allow_new:
        assert set(after) == set(before), f"new files {sorted(set(after) - set(before))}"
