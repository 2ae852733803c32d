"""The include root through the commands: `translate DIR`, `check`, `--include-root`, a scene's
`include_root`, the batch cache, and a render whose lighting comes from a climbing include.

The project is a copy of the corpus's `preprocess/project` (an XNA-style `Effects/` folder
beside `Common/` and `Helpers/`), made in a temporary folder; each test sets the current
folder, since the default root depends on it.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fxcompat.cli import main
from fxcompat.compare import compare_images
from fxcompat.diagnostics import FxError
from fxcompat.scene_file import load_scene
from tests.corpus_layout import CORPUS

CLIMBING = "Effects/climbing-include.fx"
WRONG_CASE = "Effects/wrong-case-include.fx"
TWO_UP = "Effects/Water/two-levels-up.fx"
SIDE = 24


@pytest.fixture()
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """tmp/project (the corpus's project layout), the current folder tmp/elsewhere."""
    shutil.copytree(CORPUS / "preprocess" / "project", tmp_path / "project")
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path / "elsewhere")
    return tmp_path / "project"


def summary(out: Path) -> dict[str, Any]:
    rows = json.loads((out / "summary.json").read_text())["files"]
    return {row["file"]: row for row in rows}


# ---- folders, single files and --include-root --------------------------------------------------


def test_translate_dir_reads_the_sibling_common_folder_inside_the_folder_given(
    project: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    assert main(["translate", str(project), "-o", str(out), "--jobs", "1"]) == 0
    rows = summary(out)
    assert sorted(rows) == sorted([CLIMBING, WRONG_CASE, TWO_UP])
    assert all(row["result"] == "ok" for row in rows.values())
    assert (out / CLIMBING / "Lit.Pass0.frag").is_file()
    warnings = [d["message"] for d in rows[WRONG_CASE]["diagnostics"]]
    assert len(warnings) == 3 and all("in another case: found" in w for w in warnings)
    # Given only Effects/, the root is that folder: the climb to Common/ leaves it.
    narrow = tmp_path / "narrow"
    assert main(["translate", str(project / "Effects"), "-o", str(narrow), "--jobs", "1"]) == 1
    error = summary(narrow)["climbing-include.fx"]["first_error"]
    assert (
        "error X1507: include path '..\\Common\\Transform.fxh' leads outside the include " in error
    )
    assert f"root '{project / 'Effects'}' (the folder the command was given)" in error
    assert not (narrow / "climbing-include.fx").exists()
    wide = ["--include-root", str(project)]
    assert (
        main(["translate", str(project / "Effects"), "-o", str(narrow), "--jobs", "1", *wide]) == 0
    )
    capsys.readouterr()


def test_check_one_file_under_the_current_folder_or_with_include_root(
    project: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    effect = project / CLIMBING
    assert main(["check", str(effect)]) == 1  # not under the current folder: its own folder
    assert f"leads outside the include root '{effect.parent}' (the effect's folder)" in (
        capsys.readouterr().out
    )
    assert main(["check", str(effect), "--include-root", str(project)]) == 0
    assert "ok, 1 technique, 1 pass" in capsys.readouterr().out
    monkeypatch.chdir(project)
    assert main(["check", CLIMBING, "--json"]) == 0
    (report,) = json.loads(capsys.readouterr().out)["files"]
    assert (report["file"], report["result"], report["diagnostics"]) == (CLIMBING, "ok", [])
    assert main(["check", "Effects"]) == 1  # a folder given is the root: Effects/ alone
    assert "(the folder the command was given)" in capsys.readouterr().out


def test_an_include_root_that_does_not_hold_the_effect_is_an_option_error(
    project: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    elsewhere = tmp_path / "elsewhere"
    for command in ("translate", "inspect"):
        assert main([command, str(project / CLIMBING), "--include-root", str(elsewhere)]) == 1
        message = capsys.readouterr().err.strip()
        assert message == (
            f"error E0300: the include root '{elsewhere}' does not contain the effect "
            f"'{project / CLIMBING}'; give a folder the effect lies in"
        )
    assert main(["check", str(project), "--include-root", str(elsewhere)]) == 1
    assert capsys.readouterr().out.count("error E0300: the include root") == 3
    args = ["translate", str(project / CLIMBING), "--include-root", str(project / "nowhere")]
    assert main(args) == 1
    assert capsys.readouterr().err.strip() == (
        f"error E0300: the include root '{project / 'nowhere'}' does not exist"
    )


def test_the_batch_cache_keys_on_the_climbing_includes_read(
    project: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    translate = ["translate", str(project), "-o", str(out), "--jobs", "1"]
    assert main(translate) == 0
    assert main(translate) == 0
    assert {row["result"] for row in summary(out).values()} == {"cached"}
    surface = project / "Helpers" / "Surface.fxh"
    surface.write_text(surface.read_text().replace("2.0 - 1.0", "2.0 - 1.000"))
    assert main(translate) == 0
    redone = {file for file, row in summary(out).items() if row["result"] == "ok"}
    assert redone == {CLIMBING, WRONG_CASE}  # the two that include Helpers/Surface.fxh
    assert main([*translate, "--include-root", str(project)]) == 0  # another root: all again
    assert {row["result"] for row in summary(out).values()} == {"ok"}
    capsys.readouterr()


# ---- scene files ------------------------------------------------------------------------------

SCENE = f"""\
effect = "../Effects/climbing-include.fx"
{{root}}
[output]
size = [{SIDE}, {SIDE}]
format = "npy"

[[model]]
path = "quad"
"""


def scene_file(project: Path, root_line: str, name: str = "lit.toml") -> Path:
    path = project / "scenes" / name
    path.parent.mkdir(exist_ok=True)
    path.write_text(SCENE.format(root=root_line))
    return path


def test_a_scenes_include_root_is_relative_to_it_and_must_hold_its_effect(
    project: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # The scene's own root is its folder (scenes/), so it reads the project beside it only
    # with --allow-outside.
    outside = ["--allow-outside", str(project)]
    scene = load_scene(scene_file(project, 'include_root = ".."'), allow_outside=[project])
    assert scene.include_root == project / "scenes" / ".."
    lit = str(project / "scenes" / "lit.toml")
    assert main(["render", lit, *outside, "-o", str(tmp_path / "a.npy")]) == 0
    without = scene_file(project, "", "without.toml")
    assert main(["render", str(without), *outside, "-o", str(tmp_path / "b.npy")]) == 1
    assert "(the effect's folder)" in capsys.readouterr().err
    assert not (tmp_path / "b.npy").exists()
    for value, words in (
        ('"../Helpers"', "'include_root' '{}' does not contain the effect"),
        ('"../nowhere"', "'include_root': no such directory '{}'"),
    ):
        bad = scene_file(project, f"include_root = {value}", "bad.toml")
        with pytest.raises(FxError) as raised:
            load_scene(bad, allow_outside=[project])
        (diag,) = raised.value.diagnostics
        shown = project / "scenes" / json.loads(value)
        assert words.format(shown) in diag.message
        assert diag.span is not None and (diag.span.line, diag.span.col) == (2, 1)
    args = ["render", str(project / "scenes" / "lit.toml"), "--include-root", str(project)]
    assert main([*args, "-o", str(tmp_path / "c.npy")]) == 1  # the scene says it
    assert "--include-root cannot be used with a scene file" in capsys.readouterr().err


def test_render_dir_uses_the_folder_given_when_it_holds_the_effect(
    project: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (project / "lit.toml").write_text(SCENE.format(root="").replace("../Effects", "Effects"))
    out = tmp_path / "renders"
    assert main(["render", str(project), "-o", str(out), "--jobs", "1"]) == 0
    assert np.load(out / "lit.npy").shape == (SIDE, SIDE, 4)
    capsys.readouterr()


# ---- pixels -----------------------------------------------------------------------------------


def expected_lighting(side: int) -> np.ndarray:
    """What climbing-include.fx draws on the full-screen quad, from its headers' formulas:
    AmbientLightColor + LightDiffuseColor * saturate(dot(DomeNormal(uv), -L)), opaque."""
    centre = (np.arange(side) + 0.5) / side
    u, v = np.meshgrid(centre, centre)  # UV (0, 0) is the top-left pixel
    normal = np.stack([u * 2 - 1, -(v * 2 - 1), np.ones_like(u)], axis=-1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    light = np.array([-0.5, -0.5, -0.7071068])
    lambert = np.clip(normal @ -(light / np.linalg.norm(light)), 0.0, 1.0)
    rgb = np.array([0.1, 0.1, 0.2]) + np.array([0.9, 0.6, 0.3]) * lambert[..., None]
    return np.concatenate([rgb, np.ones((side, side, 1))], axis=-1)


def test_lighting_from_a_climbing_include_is_drawn_by_gl_and_the_reference_alike(
    project: Path, tmp_path: Path, gl_ctx: Any, capsys: pytest.CaptureFixture[str]
) -> None:
    common = [
        "render", str(project / CLIMBING), "--model", "quad", "--size", f"{SIDE}x{SIDE}",
        "--include-root", str(project),
    ]  # fmt: skip
    assert main([*common, "-o", str(tmp_path / "gl.npy")]) == 0
    assert main([*common, "--renderer", "reference", "-o", str(tmp_path / "ref.npy")]) == 0
    gl, reference = np.load(tmp_path / "gl.npy"), np.load(tmp_path / "ref.npy")
    expected = expected_lighting(SIDE)
    assert np.ptp(expected[..., 0]) > 0.5  # the light falls off across the dome
    np.testing.assert_allclose(gl, expected, atol=1e-5)
    np.testing.assert_allclose(reference, expected, atol=1e-5)
    agreement = compare_images(gl, reference, 1 / 255)
    assert agreement.max_error <= 1e-4 and agreement.over_share == 0.0
    capsys.readouterr()
