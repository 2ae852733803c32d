"""Reference images: the `assert_matches_reference` fixture and the check behind it.

`assert_matches_reference("normalmap/sphere-brick", image)` compares a render with the
checked-in `tests/references/normalmap/sphere-brick.png` (see `fxcompat.compare`). On a
mismatch the test fails with the metrics, and the heat-map and the render are written to the
test's pytest tmp directory, never into the repository. `pytest --update-references` rewrites
the reference instead, and that is the only way a reference changes.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from fxcompat.compare import (
    DEFAULT_TOLERANCE,
    as_rgba,
    compare_images,
    diff_heatmap,
    format_comparison,
    load_image,
    size_text,
    to_rgba8,
    verdict,
    write_png,
)

REFERENCES = Path(__file__).resolve().parent / "references"
ROOT = REFERENCES.parent.parent


def check_reference(
    reference: Path,
    image: Any,
    *,
    out_dir: Path,
    update: bool = False,
    tolerance: float = DEFAULT_TOLERANCE,
    allow_share: float = 0.0,
) -> None:
    """Compare `image` (uint8 or 0-1 float, (h, w, 3|4)) with the PNG `reference`; with
    `update`, write it as the reference instead. Fails the test on a mismatch."""
    actual = as_rgba(image, "the render")
    if update:
        write_png(reference, to_rgba8(actual))
        return
    shown = _shown(reference)
    stem = reference.stem
    if not reference.exists():
        write_png(out_dir / f"{stem}.actual.png", to_rgba8(actual))
        pytest.fail(
            f"no reference image {shown}; the render is in {out_dir / (stem + '.actual.png')}. "
            "Run pytest --update-references to create it, look at it, and check it in."
        )
    expected = load_image(reference)
    if expected.shape != actual.shape:
        write_png(out_dir / f"{stem}.actual.png", to_rgba8(actual))
        pytest.fail(
            f"the render is {size_text(actual)} but {shown} is {size_text(expected)} "
            "(rerun with --update-references if the change is intended)"
        )
    result = compare_images(expected, actual, tolerance)
    if result.within(allow_share):
        return
    heatmap, render = out_dir / f"{stem}.diff.png", out_dir / f"{stem}.actual.png"
    write_png(heatmap, diff_heatmap(expected, actual, tolerance=tolerance))
    write_png(render, to_rgba8(actual))
    pytest.fail(
        f"the render differs from {shown}: {verdict(result, allow_share)}\n"
        f"{format_comparison(result)}\n  heat-map       {heatmap}\n  render         {render}\n"
        "(rerun with --update-references if the change is intended)"
    )


def _shown(path: Path) -> str:
    try:
        return str(path.relative_to(ROOT))
    except ValueError:
        return str(path)


@pytest.fixture()
def assert_matches_reference(request: pytest.FixtureRequest, tmp_path: Path) -> Callable[..., None]:
    """`assert_matches_reference(name, image, tolerance=2/255, allow_share=0.0)` checks
    `image` against tests/references/<name>.png (a `/` in `name` is a subfolder)."""
    update = bool(request.config.getoption("--update-references"))

    def check(
        name: str, image: Any, *, tolerance: float = DEFAULT_TOLERANCE, allow_share: float = 0.0
    ) -> None:
        check_reference(
            REFERENCES / f"{name}.png",
            image,
            out_dir=tmp_path,
            update=update,
            tolerance=tolerance,
            allow_share=allow_share,
        )

    return check
