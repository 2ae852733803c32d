"""The hostile-input sweep: every case of `tests/hostile/cases.py` through `check`,
`translate` and `render`, each in a child process under the harness's time and
address-space limits. Each run ends in time, with no traceback; a failure is exit status 1
with a message (located where the case says it can be) and leaves no output; the input file
is never changed."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.hostile.cases import CASES, Case
from tests.hostile.harness import Run, digests, handled, located, run_fxcompat, unchanged

# check covers the front end and the driver's compile, translate the writing of outputs,
# render the content and the draw (inspect shares check's stages).
COMMANDS = {
    "check": lambda fx, out: ["check", str(fx)],
    "translate": lambda fx, out: ["translate", str(fx), "-o", str(out / "glsl")],
    "render": lambda fx, out: [
        *("render", str(fx), "--model", "sphere", "--size", "16x16"),
        *("-o", str(out / "lab.png")),
    ],
}


# check in make test; translate and render, a few seconds each, in make fuzz
@pytest.mark.parametrize(
    "command", [c if c == "check" else pytest.param(c, marks=pytest.mark.slow) for c in COMMANDS]
)
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_a_hostile_effect_is_handled(case: Case, command: str, tmp_path: Path) -> None:
    lab = tmp_path / "lab"
    lab.mkdir()
    fx = lab / "lab.fx"
    fx.write_bytes(case.content())
    out = tmp_path / "out"
    out.mkdir()
    before = digests(lab)
    run = run_fxcompat(COMMANDS[command](fx, out), lab)
    allowed = {True: (0,), False: (1,), None: (0, 1)}[case.ok]
    handled(run, ok=allowed)
    unchanged(before, lab, allow_new=False)
    if run.status == 1:  # (check reports on stdout, the others on stderr)
        said = Run(run.status, "", run.stdout + run.stderr)
        assert "error" in said.stderr, said.stderr[-2000:]
        if case.located:
            located(said)
        assert list(out.iterdir()) == [], f"a failed {command} wrote {list(out.iterdir())}"
