"""The hostile-input harness itself: a good input passes, and the checks catch what they
are for (a traceback, a hang, a rewritten file)."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.hostile.harness import Run, digests, handled, run_fxcompat, unchanged


def test_a_good_run_is_handled(tmp_path: Path) -> None:
    handled(run_fxcompat(["--version"], tmp_path), ok=(0,))


def test_the_checks_catch_what_they_are_for(tmp_path: Path) -> None:
    with pytest.raises(AssertionError, match="KeyError"):
        handled(Run(1, "", "Traceback (most recent call last):\n  ...\nKeyError: 'x'\n"))
    with pytest.raises(AssertionError, match="time limit"):
        handled(Run(None, "", ""))
    (tmp_path / "a.fx").write_text("float4 x;", encoding="utf-8")
    before = digests(tmp_path)
    (tmp_path / "a.fx").write_text("rewritten", encoding="utf-8")
    with pytest.raises(AssertionError, match="rewritten"):
        unchanged(before, tmp_path)
