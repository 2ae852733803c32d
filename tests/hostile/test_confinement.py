"""A scene file reads only inside its root: an absolute path, a `..` that climbs out and a
symbolic link that leads out are refused before anything there is opened (so nothing of the
file is echoed), unless `--allow-outside` opens that folder; paths given on the command line
are the user's own and are read wherever they are."""

from __future__ import annotations

from pathlib import Path

from tests.conftest import ROOT
from tests.hostile.harness import digests, handled, located, run_fxcompat, unchanged

BRICK = ROOT / "textures" / "brick_color.png"
SPHERE = ROOT / "models" / "sphere.obj"


def lab(tmp_path: Path, text: str) -> Path:
    """tmp_path/lab/scene.toml with `text`; the lab is the current folder of the run, so it
    is the scene's root."""
    folder = tmp_path / "lab"
    folder.mkdir()
    (folder / "scene.toml").write_text(text, encoding="utf-8")
    return folder


def render(folder: Path, *extra: str) -> list[str]:
    return ["render", "scene.toml", "-o", str(folder / "out.png"), *extra]


def test_a_scene_effect_of_etc_passwd_is_refused_unread(tmp_path: Path) -> None:
    folder = lab(tmp_path, 'effect = "/etc/passwd"\n[[model]]\npath = "sphere"\n')
    run = run_fxcompat(render(folder), folder)
    handled(run)
    located(run)
    assert "scene.toml(1,1): error X1507: 'effect': \"/etc/passwd\": it is an absolute path" in (
        run.stderr
    )
    first = Path("/etc/passwd").read_text(encoding="utf-8", errors="replace").splitlines()
    if first and first[0].strip():
        assert first[0] not in run.stdout + run.stderr
    assert not (folder / "out.png").exists()


def test_include_dirs_of_the_file_system_root_are_refused(tmp_path: Path) -> None:
    folder = lab(tmp_path, 'include_dirs = ["/"]\n[[model]]\npath = "sphere"\n')
    run = run_fxcompat(render(folder), folder)
    handled(run)
    located(run)
    assert "scene.toml(1,1): error E0300: 'include_dirs': \"/\": it is an absolute path" in (
        run.stderr
    )


def test_include_dirs_that_climb_out_are_refused(tmp_path: Path) -> None:
    folder = lab(tmp_path, 'include_dirs = [".."]\n[[model]]\npath = "sphere"\n')
    run = run_fxcompat(render(folder), folder)
    handled(run)
    located(run)
    assert "'include_dirs': \"..\": it climbs out of the scene's root" in run.stderr


def test_an_absolute_texture_path_in_a_scene_is_refused(tmp_path: Path) -> None:
    text = f'[[model]]\npath = "quad"\n[textures]\nTexture = "{BRICK.as_posix()}"\n'
    folder = lab(tmp_path, text)
    run = run_fxcompat(render(folder), folder)
    handled(run)
    located(run)
    assert "scene.toml(4,1): error E0101: [textures] Texture:" in run.stderr
    assert "it is an absolute path outside the scene's root" in run.stderr


def test_a_model_path_that_climbs_out_is_refused(tmp_path: Path) -> None:
    (tmp_path / "secret.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    folder = lab(tmp_path, '[[model]]\npath = "../secret.obj"\n')
    before = digests(tmp_path)
    run = run_fxcompat(render(folder), folder)
    handled(run)
    located(run)
    assert 'scene.toml(2,1): error E0100: [[model]] #1 path: "../secret.obj": it climbs out' in (
        run.stderr
    )
    unchanged(before, tmp_path)


def test_a_symlink_leaving_the_root_is_refused_like_a_climb(tmp_path: Path) -> None:
    folder = lab(tmp_path, '[[model]]\npath = "quad"\n[textures]\nTexture = "brick.png"\n')
    (folder / "brick.png").symlink_to(BRICK)
    run = run_fxcompat(render(folder), folder)
    handled(run)
    located(run)
    assert '[textures] Texture: "brick.png": a symbolic link on it leads outside' in run.stderr


def test_allow_outside_lets_a_scene_read_that_folder(tmp_path: Path) -> None:
    text = (
        f'[[model]]\npath = "{SPHERE.as_posix()}"\n'
        f'[textures]\nTexture = "{BRICK.as_posix()}"\n[output]\nsize = [16, 16]\n'
    )
    folder = lab(tmp_path, text)
    refused = run_fxcompat(render(folder), folder)
    handled(refused)
    allowed = run_fxcompat(render(folder, "--allow-outside", str(ROOT)), folder)
    handled(allowed, ok=(0,))
    assert (folder / "out.png").is_file()


def test_allow_outside_must_be_a_folder(tmp_path: Path) -> None:
    folder = lab(tmp_path, '[[model]]\npath = "sphere"\n')
    run = run_fxcompat(render(folder, "--allow-outside", "nowhere"), folder)
    handled(run)
    assert "error E0300: --allow-outside 'nowhere' does not exist" in run.stderr


def test_command_line_paths_are_the_users_own_and_not_confined(tmp_path: Path) -> None:
    args = ["render", "--texture", f"Texture={BRICK}", "--size", "16x16", "-o", "out.png"]
    run = run_fxcompat(args, tmp_path)
    handled(run, ok=(0,))
    assert (tmp_path / "out.png").is_file()


def test_a_folder_of_scenes_is_their_root_and_allow_outside_opens_another(
    tmp_path: Path,
) -> None:
    scenes, shared = tmp_path / "scenes", tmp_path / "shared"
    (scenes / "lab").mkdir(parents=True)
    shared.mkdir()
    (shared / "brick.png").write_bytes(BRICK.read_bytes())
    (scenes / "lab" / "a.toml").write_text(
        '[[model]]\npath = "quad"\n[output]\nsize = [16, 16]\n'
        '[textures]\nTexture = "../../shared/brick.png"\n',
        encoding="utf-8",
    )
    args = ["render", "scenes", "-o", "out", "--jobs", "1"]
    refused = run_fxcompat(args, tmp_path)
    handled(refused)
    assert "it climbs out of the scene's root 'scenes' (the folder the command was given)" in (
        refused.stdout + refused.stderr
    )
    allowed = run_fxcompat([*args, "--allow-outside", "shared"], tmp_path)
    handled(allowed, ok=(0,))
    assert (tmp_path / "out" / "lab" / "a.png").is_file()
