"""The preview rig on effects named the way real ones are: every effect of the naming corpus
(`tests/corpus/realworld/naming/`, one row each in `tests/realworld_naming.py`) is drawn by
`fxcompat render FX -o OUT.png --json` with no other option, as a student drops a file in.

Each must draw its object (at least 1% of the image, in at least 8 colours, against the
CornflowerBlue background), the reference renderer must draw the same image (mean difference
at most 1/255), and the rig's report of what it filled in (the `bindings` list's `text`
lines) must equal `tests/expected/preview/<effect>.txt` (written by `pytest --update-golden`;
check each by eye). With `--strict` (and the model given) the rig is off: nothing is guessed,
so the effects whose transforms only their names identify draw the bare background, those
whose lights, colours or textures stay unset one flat colour, and those that need a vertex
input the model lacks are refused, naming it.

The rig is `fxcompat/preview.py`; until it is there, this module is skipped.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

pytest.importorskip(
    "fxcompat.preview",
    reason="the preview rig (fxcompat/preview.py) is not there yet: these tests draw the "
    "naming corpus with it",
)

from fxcompat.cli import main
from tests.conftest import ROOT
from tests.realworld import REALWORLD
from tests.realworld_naming import BLANK, DRAWN, NAMING, REFUSED, Preview
from tests.test_reference import agreement

BACKGROUND = (100, 149, 237)  # XNA's CornflowerBlue, render's default clear colour
MIN_COVERAGE = 0.01
MIN_COLOURS = 8
MEAN_LIMIT = 1 / 255

PREVIEWS = [pytest.param(p, id=p.name) for p in NAMING]


def drawn(image: np.ndarray) -> tuple[float, int]:
    """(share of pixels that are not the background, distinct colours among them) of an
    (h, w, 3 or 4) uint8 image; a pixel is background when no channel is more than 1 off."""
    rgb = image[..., :3].astype(np.int64)
    covered = np.abs(rgb - np.array(BACKGROUND)).max(axis=2) > 1
    colours = len(np.unique(rgb[covered], axis=0)) if covered.any() else 0
    return float(covered.mean()), colours


def render(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    """`fxcompat render ARGV...` in this process: (exit status, stdout, stderr)."""
    status = main(["render", *argv])
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def rendered_image(path: Path) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image.convert("RGBA"))


def report_of(stdout: str, output: Path) -> dict[str, Any]:
    """The `--json` object, checked for its shape: the output's path and the bindings."""
    report = json.loads(stdout)
    assert Path(report["output"]).resolve() == output.resolve()
    for binding in report["bindings"]:
        assert set(binding) >= {"parameter", "guess", "by", "text"}, binding
    return dict(report)


def bindings_text(report: dict[str, Any]) -> str:
    """The bindings' text lines, one per line, with the checkout's paths made relative."""
    text = "".join(f"{binding['text']}\n" for binding in report["bindings"])
    return text.replace(str(ROOT) + "/", "").replace(str(ROOT), ".")


def effect_file(preview: Preview) -> str:
    return str(REALWORLD / preview.effect.path)


@pytest.mark.parametrize("preview", PREVIEWS)
def test_the_rig_draws_the_effect_with_no_options(
    preview: Preview, tmp_path: Path, capsys: pytest.CaptureFixture[str], golden: Any, ctx: Any
) -> None:
    output = tmp_path / "preview.png"
    status, stdout, stderr = render(capsys, effect_file(preview), "-o", str(output), "--json")
    assert status == 0, stderr
    report = report_of(stdout, output)
    assert report["bindings"], "the rig filled nothing in"

    gl = rendered_image(output)
    coverage, colours = drawn(gl)
    assert coverage >= MIN_COVERAGE, f"the object covers {coverage:.2%} of the image"
    assert colours >= MIN_COLOURS, f"the object shows {colours} colours"

    reference_output = tmp_path / "reference.png"
    status, _, stderr = render(
        capsys, effect_file(preview), "-o", str(reference_output), "--renderer", "reference"
    )
    assert status == 0, stderr
    mean, _ = agreement(gl / 255.0, rendered_image(reference_output) / 255.0)
    assert mean <= MEAN_LIMIT, f"GL and the reference renderer differ by {mean * 255:.3f}/255"

    golden(f"preview/{preview.name}.txt", bindings_text(report))


@pytest.mark.parametrize("preview", PREVIEWS)
def test_strict_turns_the_rig_off(
    preview: Preview, tmp_path: Path, capsys: pytest.CaptureFixture[str], ctx: Any
) -> None:
    output = tmp_path / "strict.png"
    status, stdout, stderr = render(
        capsys,
        effect_file(preview),
        "--strict",
        "--model",
        preview.strict_model,
        "-o",
        str(output),
        "--json",
    )
    if preview.strict == REFUSED:
        assert status == 1, "drawn although the model lacks a vertex input"
        assert preview.missing in stderr, stderr
        return
    assert status == 0, stderr
    guessed = [b for b in report_of(stdout, output)["bindings"] if b["by"] != "model"]
    assert guessed == [], "--strict still guessed"  # (a particle cloud says what it holds)
    if preview.strict == BLANK:
        coverage, colours = drawn(rendered_image(output))
        assert coverage < MIN_COVERAGE or colours < MIN_COLOURS, (
            f"drawn without the rig ({coverage:.2%} covered, {colours} colours): the names "
            "alone should leave its transforms unset"
        )
    else:
        assert preview.strict == DRAWN


def test_most_of_the_corpus_needs_the_rig() -> None:
    # The strict test shows the rig is what draws these effects: most of them draw nothing
    # of their own without it, not a token few.
    blank = [p.name for p in NAMING if p.strict == BLANK]
    refused = [p.name for p in NAMING if p.strict == REFUSED]
    assert len(blank) >= len(NAMING) // 2, blank
    assert all(p.missing for p in NAMING if p.strict == REFUSED), refused


def test_drawn_counts_the_object_against_the_background() -> None:
    image = np.zeros((10, 10, 4), np.uint8)
    image[...] = (*BACKGROUND, 255)
    assert drawn(image) == (0.0, 0)
    image[0, :5, :3] = (101, 150, 238)  # within 1 of the background: still background
    assert drawn(image) == (0.0, 0)
    image[2:4, 2:4, :3] = [[(10, 20, 30), (10, 20, 31)], [(200, 0, 0), (10, 20, 30)]]
    assert drawn(image) == (0.04, 3)
