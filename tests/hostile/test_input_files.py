"""Only regular files are read, within a byte limit, before parsing: a FIFO named like an
input never hangs a command, a link to /dev/zero is not read, an oversized file is refused by
its size before a byte is read, and folder walks take regular files inside the folder only
(saying once what they left out)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.hostile.harness import digests, handled, run_fxcompat, unchanged

FLAT = """\
float4 Color = float4(1, 0, 0, 1);
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR0 { return Color; }
technique T { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""
SCENE = 'effect = "a.fx"\n[output]\nsize = [8, 8]\n[[model]]\npath = "quad"\n'
SMALL = ["--size", "8x8", "-q"]
NOT_REGULAR = "it is a FIFO, not a regular file"
pytestmark = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs are POSIX's")


@pytest.fixture()
def lab(tmp_path: Path) -> Path:
    """A good effect and scene, and a FIFO named as each kind of input."""
    (tmp_path / "a.fx").write_text(FLAT, encoding="utf-8")
    (tmp_path / "s.toml").write_text(SCENE, encoding="utf-8")
    for name in ("x.fx", "x.toml", "x.json", "x.fxh", "x.png", "x.obj"):
        os.mkfifo(tmp_path / name)
    return tmp_path


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["check", "x.fx"], f"cannot open effect file 'x.fx': {NOT_REGULAR}"),
        (["translate", "x.fx"], f"cannot open effect file 'x.fx': {NOT_REGULAR}"),
        (["inspect", "x.fx"], f"cannot open effect file 'x.fx': {NOT_REGULAR}"),
        (["render", "x.fx", "-o", "o.png"], "the effect 'x.fx' is a FIFO, not a regular file"),
        (["render", "x.toml", "-o", "o.png"], f"cannot read scene 'x.toml': {NOT_REGULAR}"),
        (
            ["render", "a.fx", "--params", "x.json", "-o", "o.png"],
            f"cannot read parameter file 'x.json': {NOT_REGULAR}",
        ),
        (
            ["render", "a.fx", "--texture", "T=x.png", "-o", "o.png"],
            "the texture T 'x.png' is a FIFO, not a regular file",
        ),
        (
            ["render", "a.fx", "--model", "x.obj", "-o", "o.png"],
            "the model 'x.obj' is a FIFO, not a regular file",
        ),
    ],
    ids=[
        "check",
        "translate",
        "inspect",
        "render-fx",
        "render-scene",
        "params",
        "texture",
        "model",
    ],
)
def test_a_fifo_named_as_an_input_is_refused_at_once(
    lab: Path, args: list[str], message: str
) -> None:
    run = run_fxcompat(args, lab)
    handled(run)
    assert message in run.stderr + run.stdout, run.stderr + run.stdout


def test_a_fifo_include_is_refused_at_the_include(lab: Path) -> None:
    (lab / "inc.fx").write_text('#include "x.fxh"\n' + FLAT, encoding="utf-8")
    run = run_fxcompat(["check", "inc.fx"], lab)
    handled(run)
    assert f"inc.fx(1,10): error X1507: cannot read include file 'x.fxh': {NOT_REGULAR}" in (
        run.stdout
    )


def test_a_fifo_named_by_a_scene_is_refused_at_its_key(lab: Path) -> None:
    (lab / "t.toml").write_text(SCENE + '[textures]\nT = "x.png"\n', encoding="utf-8")
    run = run_fxcompat(["render", "t.toml", "-o", "o.png"], lab)
    handled(run)
    assert f"t.toml(7,1): error E0101: [textures] T: cannot read 'x.png': {NOT_REGULAR}" in (
        run.stderr
    )


def test_an_oversized_model_named_by_a_scene_is_refused_at_its_key(lab: Path) -> None:
    with (lab / "big.obj").open("wb") as file:
        file.truncate(300 << 20)
    (lab / "m.toml").write_text(SCENE.replace('"quad"', '"big.obj"'), encoding="utf-8")
    run = run_fxcompat(["render", "m.toml", "-o", "o.png"], lab)
    handled(run)
    assert (
        "m.toml(5,1): error E0100: [[model]] #1 path: cannot read 'big.obj': it is 300 MiB, larger "
        "than 268435456 bytes (256 MiB), the most fxcompat reads of a model file"
    ) in run.stderr, run.stderr


def test_a_fifo_a_model_names_is_not_waited_on(lab: Path) -> None:
    # An OBJ's mtllib is read by trimesh through fxcompat's checks: it skips the material.
    (lab / "m.mtl").unlink(missing_ok=True)
    os.mkfifo(lab / "m.mtl")
    obj = "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nusemtl red\nf 1 2 3\n"
    (lab / "t.obj").write_text(obj, encoding="utf-8")
    run = run_fxcompat(["render", "a.fx", "--model", "t.obj", *SMALL, "-o", "o.png"], lab)
    handled(run, ok=(0,))
    assert (lab / "o.png").is_file()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["render", "zero.toml", "-o", "o.png"], "cannot read scene 'zero.toml'"),
        (["check", "zero.fx"], "cannot open effect file 'zero.fx'"),
        (["render", "a.fx", "--params", "zero.json", "-o", "o.png"], "cannot read parameter"),
    ],
    ids=["scene", "effect", "params"],
)
def test_a_link_to_dev_zero_is_not_read(lab: Path, args: list[str], message: str) -> None:
    for name in ("zero.toml", "zero.fx", "zero.json"):
        (lab / name).symlink_to("/dev/zero")
    run = run_fxcompat(args, lab)
    handled(run)
    assert message in run.stderr + run.stdout
    assert "it is a character device, not a regular file" in run.stderr + run.stdout


@pytest.mark.parametrize(
    ("name", "size", "args", "message"),
    [
        (
            "big.json",
            1 << 30,
            ["render", "a.fx", "--params", "big.json", "-o", "o.png"],
            "cannot read parameter file 'big.json': it is 1 GiB, larger than 16777216 bytes "
            "(16 MiB), the most fxcompat reads of a parameter file",
        ),
        (
            "big.toml",
            2 << 20,
            ["render", "big.toml", "-o", "o.png"],
            "cannot read scene 'big.toml': it is 2 MiB, larger than 1048576 bytes (1 MiB), "
            "the most fxcompat reads of a scene file",
        ),
        (
            "big.fx",
            17 << 20,
            ["check", "big.fx"],
            "cannot open effect file 'big.fx': it is 17 MiB, larger than 16777216 bytes",
        ),
    ],
    ids=["params", "scene", "effect"],
)
def test_an_oversized_input_is_refused_by_its_size(
    lab: Path, name: str, size: int, args: list[str], message: str
) -> None:
    # Sparse: the file claims its size without the disk (or this test) writing it.
    with (lab / name).open("wb") as file:
        file.truncate(size)
    run = run_fxcompat(args, lab)
    handled(run)
    assert message in run.stderr + run.stdout, run.stderr + run.stdout


def _folder(lab: Path, suffix: str) -> Path:
    """labs/ holding a good file, a FIFO with `suffix` and a link out to a file beside it."""
    labs, outside = lab / "labs", lab / "outside"
    labs.mkdir()
    outside.mkdir()
    (labs / "a.fx").write_text(FLAT, encoding="utf-8")
    (labs / "s.toml").write_text(SCENE, encoding="utf-8")
    os.mkfifo(labs / f"pipe{suffix}")
    (outside / f"secret{suffix}").write_text("this is not HLSL {", encoding="utf-8")
    (labs / f"link{suffix}").symlink_to(Path("..", "outside", f"secret{suffix}"))
    return labs


NOTE = "note: skipped under 'labs', as fxcompat reads only regular files inside the folder: "


def test_check_of_a_folder_takes_regular_files_inside_it(lab: Path) -> None:
    _folder(lab, ".fx")
    run = run_fxcompat(["check", "labs"], lab)
    handled(run, ok=(0,))
    assert f"{NOTE}'link.fx' (a link out of it), 'pipe.fx' (a FIFO)\n" in run.stderr
    assert run.stderr.count("note: skipped") == 1
    assert "checked 1 file: 1 clean" in run.stdout


def test_translate_of_a_folder_takes_regular_files_inside_it(lab: Path) -> None:
    _folder(lab, ".fx")
    before = digests(lab / "outside")
    run = run_fxcompat(["translate", "labs", "-o", "out", "--jobs", "1"], lab)
    handled(run, ok=(0,))
    assert f"{NOTE}'link.fx' (a link out of it), 'pipe.fx' (a FIFO)\n" in run.stderr
    assert sorted(p.name for p in (lab / "out").iterdir() if not p.name.startswith(".")) == [
        "a.fx",
        "summary.json",
        "summary.md",
    ]
    unchanged(before, lab / "outside", allow_new=False)


def test_render_of_a_folder_skips_a_fifo_scene(lab: Path) -> None:
    _folder(lab, ".toml")
    run = run_fxcompat(["render", "labs", "-o", "out", "--jobs", "1", "-q"], lab)
    handled(run, ok=(0,))
    assert f"{NOTE}'link.toml' (a link out of it), 'pipe.toml' (a FIFO)\n" in run.stderr
    assert (lab / "out" / "s.png").is_file()


def test_a_folder_of_nothing_but_a_fifo_is_an_error_not_a_hang(lab: Path) -> None:
    (lab / "only").mkdir()
    os.mkfifo(lab / "only" / "x.fx")
    run = run_fxcompat(["translate", "only", "-o", "out"], lab)
    handled(run)
    assert "error E0300: there is no .fx file under 'only'" in run.stderr


def test_a_link_inside_the_folder_is_taken(lab: Path) -> None:
    labs = lab / "labs"
    labs.mkdir()
    (labs / "a.fx").write_text(FLAT, encoding="utf-8")
    (labs / "b.fx").symlink_to("a.fx")
    run = run_fxcompat(["check", "labs", "-q"], lab)
    handled(run, ok=(0,))
    assert "note: skipped" not in run.stderr


# ---- the one reader and the writers' checks, in this process -----------------------------------


def test_the_reader_takes_up_to_its_limit_and_not_a_byte_more(tmp_path: Path) -> None:
    from fxcompat.files import InputFileError, read_input

    (tmp_path / "ten").write_bytes(b"0123456789")
    assert read_input(tmp_path / "ten", 10, "a test file") == b"0123456789"
    with pytest.raises(InputFileError, match=r"it is 10 bytes, larger than 9 bytes \(9 bytes\)"):
        read_input(tmp_path / "ten", 9, "a test file")
    with pytest.raises(InputFileError, match="it is a folder, not a regular file"):
        read_input(tmp_path, 10, "a test file")
    with pytest.raises(FileNotFoundError):
        read_input(tmp_path / "missing", 10, "a test file")


def test_a_file_read_in_a_guard_is_never_replaced(tmp_path: Path) -> None:
    from fxcompat.diagnostics import FxError
    from fxcompat.files import guarding_inputs, read_input, write_bytes_atomically

    (tmp_path / "in.fx").write_bytes(b"kept")
    with guarding_inputs():
        read_input(tmp_path / "in.fx", 100, "an effect or include file")
        with guarding_inputs():  # nested: the same guard
            with pytest.raises(FxError, match="it is an input of this run"):
                write_bytes_atomically(tmp_path / "in.fx", b"lost")
        write_bytes_atomically(tmp_path / "other.png", b"new")
    assert (tmp_path / "in.fx").read_bytes() == b"kept"
    write_bytes_atomically(tmp_path / "in.fx", b"outside a guard, a file like any other")


def test_a_socket_or_a_block_device_is_never_an_output(tmp_path: Path) -> None:
    import socket
    import stat

    from fxcompat.diagnostics import FxError
    from fxcompat.files import write_output

    server = socket.socket(socket.AF_UNIX)
    try:
        server.bind(str(tmp_path / "s.png"))
        with pytest.raises(FxError, match="it is a socket; fxcompat writes regular files"):
            write_output(tmp_path / "s.png", b"png")
    finally:
        server.close()
    if os.geteuid() == 0:  # a node of our own; the numbers are those of a loop device
        os.mknod(tmp_path / "disk.png", 0o600 | stat.S_IFBLK, os.makedev(7, 0))
        with pytest.raises(FxError, match="it is a block device; fxcompat writes regular"):
            write_output(tmp_path / "disk.png", b"png")
        assert stat.S_ISBLK((tmp_path / "disk.png").lstat().st_mode)
