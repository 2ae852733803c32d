"""A fixed-seed slice of the scene, params-JSON and OBJ fuzzer (`make fuzz` runs hundreds of
each): every mutant ends in an image or a located error, with no traceback and no hang. The
slice runs in a child process under the fuzzer's own address-space limit, so a mutant that
would take the machine's memory fails this test instead of the machine."""

from __future__ import annotations

import subprocess
import sys

import pytest

from tests.conftest import ROOT


@pytest.mark.parametrize("kind", ["scene", "params", "obj"])
def test_mutated_inputs_end_in_an_image_or_a_located_error(kind: str) -> None:
    argv = ["--kind", kind, "--seed", "3", "--count", "60"]
    done = subprocess.run(
        [sys.executable, "-m", "tests.input_fuzzing", *argv],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr[-3000:]
    assert " 0 tracebacks, 0 hangs, 0 refusals without a place" in done.stdout, done.stdout
