"""Every scene in `scenes/` (one per effect in `effects/`): the GL render matches its checked-in
reference image, and agrees with the numpy reference renderer at 256 x 256 within 0.5/255 mean
error and 0.1% of pixels over 4/255 (the issue's bound; the displacement grid's steep
silhouettes are allowed 0.3%: its edge pixels fall either way with sub-pixel differences in
the displaced vertices)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import pytest

from fxcompat.compare import as_rgba, compare_images
from fxcompat.scene import render_scene
from fxcompat.scene_file import load_scene

ROOT = Path(__file__).resolve().parent.parent
SCENES = sorted((ROOT / "scenes").glob("*.toml"))
SILHOUETTE_SHARE = {"Displacement": 0.003}


def test_every_effect_has_a_scene() -> None:
    effects = {p.stem for p in (ROOT / "effects").glob("*.fx")}
    assert effects <= {p.stem for p in SCENES}


@pytest.mark.parametrize("scene_file", SCENES, ids=lambda p: p.stem)
def test_scene_matches_its_reference_image(
    ctx: Any, scene_file: Path, assert_matches_reference: Any
) -> None:
    scene = dataclasses.replace(load_scene(scene_file), size=(64, 64))
    assert_matches_reference(f"scenes/{scene_file.stem}", render_scene(scene, ctx=ctx))


@pytest.mark.parametrize("scene_file", SCENES, ids=lambda p: p.stem)
def test_gl_and_the_reference_renderer_agree(ctx: Any, scene_file: Path) -> None:
    scene = dataclasses.replace(load_scene(scene_file), size=(256, 256))
    gl = render_scene(scene, ctx=ctx)
    reference = render_scene(dataclasses.replace(scene, renderer="reference"))
    result = compare_images(as_rgba(gl), as_rgba(reference), 4 / 255)
    assert result.mean_error <= 0.5 / 255, result
    assert result.over_share <= SILHOUETTE_SHARE.get(scene_file.stem, 0.001), result
