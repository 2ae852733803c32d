"""`-o` never destroys an input or a special file: an output that is one of the run's inputs
(the effect, an include, a scene, a texture, a model, a params file) is refused, a folder is
a clear error, a device or a FIFO is written as a stream and stays what it was, and a link is
neither followed nor replaced. Folder outputs and compare's heat-map keep the same rules."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from tests.hostile.harness import Run, digests, handled, run_fxcompat, unchanged

FLAT = """\
float4 Color = float4(1, 0, 0, 1);
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR0 { return Color; }
technique T { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""
TEXTURED = """\
texture Tex;
sampler S = sampler_state { Texture = <Tex>; };
float4 VS(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return p; }
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv); }
technique T { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""
INCLUDING = '#include "common.fxh"\n' + FLAT.replace("float4 Color = float4(1, 0, 0, 1);\n", "")
TRIANGLE = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n"
SMALL = ["--size", "8x8", "-q"]
pytestmark = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs and devices are POSIX's")


@pytest.fixture()
def lab(tmp_path: Path) -> Path:
    """A folder of inputs: effects, an include, a scene, a texture, a model, a params file."""
    from PIL import Image

    (tmp_path / "a.fx").write_text(FLAT, encoding="utf-8")
    (tmp_path / "tex.fx").write_text(TEXTURED, encoding="utf-8")
    (tmp_path / "inc.fx").write_text(INCLUDING, encoding="utf-8")
    (tmp_path / "common.fxh").write_text("float4 Color = 1;\n", encoding="utf-8")
    (tmp_path / "tri.obj").write_text(TRIANGLE, encoding="utf-8")
    (tmp_path / "p.json").write_text('{"Color": [0, 1, 0, 1]}\n', encoding="utf-8")
    Image.new("RGBA", (2, 2), (9, 99, 199, 255)).save(tmp_path / "tex.png")
    scene = 'effect = "tex.fx"\n[output]\nsize = [8, 8]\n[[model]]\npath = "quad"\n'
    (tmp_path / "s.toml").write_text(scene + '[textures]\nTex = "tex.png"\n', encoding="utf-8")
    return tmp_path


def refused(run: Run, path: str, why: str, *, status: int = 1) -> None:
    """The run failed cleanly with the E0300 naming the output and saying why."""
    handled(run, ok=(status,))
    assert f"error E0300: cannot write {path!r}: {why}" in run.stderr, run.stderr


@pytest.mark.parametrize(
    ("args", "output", "what"),
    [
        (["render", "a.fx", "--model", "quad"], "a.fx", "an effect or include file"),
        (["render", "tex.fx", "--texture", "Tex=tex.png"], "tex.png", "a texture file"),
        (["render", "s.toml"], "s.toml", "a scene file"),
        (["render", "s.toml"], "tex.png", "a texture file"),
        (["render", "inc.fx", "--model", "quad"], "common.fxh", "an effect or include file"),
        (["render", "a.fx", "--params", "p.json"], "p.json", "a parameter file"),
        (["render", "a.fx", "--model", "tri.obj"], "tri.obj", "a model file"),
    ],
    ids=["effect", "texture", "scene", "scene-texture", "include", "params", "model"],
)
def test_an_output_that_is_an_input_is_refused(
    lab: Path, args: list[str], output: str, what: str
) -> None:
    before = digests(lab)
    run = run_fxcompat([*args, *SMALL, "-o", output], lab)
    refused(run, output, f"it is an input of this run ({what}")
    unchanged(before, lab, allow_new=False)


def test_an_output_that_is_a_hard_link_to_an_input_is_refused(lab: Path) -> None:
    # The same file under another name: compared by inode, not by name.
    os.link(lab / "a.fx", lab / "out.png")
    before = digests(lab)
    run = run_fxcompat(["render", "a.fx", "--model", "quad", *SMALL, "-o", "out.png"], lab)
    refused(run, "out.png", "it is an input of this run (an effect or include file, 'a.fx')")
    unchanged(before, lab, allow_new=False)


def test_translate_into_an_existing_file_is_refused(lab: Path) -> None:
    before = digests(lab)
    run = run_fxcompat(["translate", "a.fx", "-o", "a.fx"], lab)
    refused(run, "a.fx", "it is an input of this run (an effect or include file, 'a.fx')")
    unchanged(before, lab, allow_new=False)


def test_an_existing_folder_as_the_image_is_a_clear_error(lab: Path) -> None:
    (lab / "out").mkdir()
    before = digests(lab)
    run = run_fxcompat(["render", "a.fx", "--model", "quad", *SMALL, "-o", "out"], lab)
    refused(run, "out", "it is a folder, not a file")
    unchanged(before, lab, allow_new=False)
    assert (lab / "out").is_dir() and not any((lab / "out").iterdir())


def test_a_device_is_written_as_a_stream_and_stays_a_device(lab: Path) -> None:
    # /dev/full takes no bytes (ENOSPC). As root a node of our own (the same device numbers)
    # is used, so a failure could only ever replace that one, never the system's.
    device = Path("/dev/full")
    if os.geteuid() == 0:
        device = lab / "full"
        os.mknod(device, 0o666 | stat.S_IFCHR, os.makedev(1, 7))
    before = digests(lab)
    run = run_fxcompat(["render", "a.fx", "--model", "quad", *SMALL, "-o", str(device)], lab)
    handled(run)
    assert f"error E0300: cannot write {str(device)!r}: " in run.stderr, run.stderr
    assert stat.S_ISCHR(device.lstat().st_mode)
    unchanged(before, lab, allow_new=False)


def test_dev_null_takes_the_image(lab: Path) -> None:
    run = run_fxcompat(["render", "a.fx", "--model", "quad", *SMALL, "-o", os.devnull], lab)
    handled(run, ok=(0,))
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)


def test_a_fifo_gets_the_image_as_a_stream_or_a_clear_error(lab: Path) -> None:
    fifo = lab / "pipe.png"
    os.mkfifo(fifo)
    run = run_fxcompat(["render", "a.fx", "--model", "quad", *SMALL, "-o", "pipe.png"], lab)
    refused(run, "pipe.png", "it is a FIFO that no process reads")  # at once, not a hang
    reader = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    try:
        run = run_fxcompat(["render", "a.fx", "--model", "quad", *SMALL, "-o", "pipe.png"], lab)
        handled(run, ok=(0,))
        assert os.read(reader, 1 << 16).startswith(b"\x89PNG\r\n\x1a\n")
    finally:
        os.close(reader)
    assert stat.S_ISFIFO(fifo.lstat().st_mode)


def test_a_link_at_the_output_is_neither_followed_nor_replaced(lab: Path) -> None:
    (lab / "elsewhere.png").write_bytes(b"kept")
    (lab / "link.png").symlink_to("elsewhere.png")
    before = digests(lab)
    run = run_fxcompat(["render", "a.fx", "--model", "quad", *SMALL, "-o", "link.png"], lab)
    refused(run, "link.png", "it is a symbolic link to 'elsewhere.png'")
    unchanged(before, lab, allow_new=False)
    assert (lab / "link.png").is_symlink()


def test_a_file_where_a_batch_translation_goes_is_kept(lab: Path) -> None:
    # translate DIR writes OUT/<file>/ as a folder: a file there (not fxcompat's) stays.
    (lab / "labs").mkdir()
    (lab / "labs" / "a.fx").write_text(FLAT, encoding="utf-8")
    (lab / "out").mkdir()
    (lab / "out" / "a.fx").write_text("mine", encoding="utf-8")
    before = digests(lab)
    run = run_fxcompat(["translate", "labs", "-o", "out", "--jobs", "1", "-q"], lab)
    handled(run)
    assert "cannot write 'out/a.fx': it is a regular file, not a folder" in run.stdout
    unchanged(before, lab)


def test_a_folder_where_a_batch_render_goes_is_kept(lab: Path) -> None:
    (lab / "scenes").mkdir()
    for name in ("s.toml", "tex.fx", "tex.png"):
        (lab / "scenes" / name).write_bytes((lab / name).read_bytes())
    (lab / "out" / "s.png").mkdir(parents=True)
    (lab / "out" / "s.png" / "note.txt").write_text("mine", encoding="utf-8")
    before = digests(lab)
    run = run_fxcompat(["render", "scenes", "-o", "out", "--jobs", "1", "-q"], lab)
    handled(run)
    assert "cannot write 'out/s.png': it is a folder, not a file" in run.stdout
    unchanged(before, lab)


@pytest.mark.parametrize(
    "args", [["check", "a.fx", "--json"], ["inspect", "a.fx", "--json"], ["inspect", "a.fx"]]
)
def test_check_and_inspect_write_nothing_but_stdout(lab: Path, args: list[str]) -> None:
    before = digests(lab)
    run = run_fxcompat(args, lab)
    handled(run, ok=(0,))
    assert run.stdout.strip()
    unchanged(before, lab, allow_new=False)


def test_compare_never_writes_its_heat_map_over_an_image_it_compares(lab: Path) -> None:
    before = digests(lab)
    run = run_fxcompat(["compare", "tex.png", "tex.png", "--diff", "tex.png"], lab)
    refused(run, "tex.png", "it is an input of this run (an image, 'tex.png')", status=2)
    unchanged(before, lab, allow_new=False)


def test_a_batch_worker_never_writes_over_a_file_its_scene_reads(lab: Path) -> None:
    # Two scenes, two workers: each worker remembers what its task read. Scene s.toml's
    # texture is OUT/s.png itself, which its render would replace.
    scenes = lab / "scenes"
    (scenes / "out").mkdir(parents=True)
    for name in ("tex.fx", "tex.png"):
        (scenes / name).write_bytes((lab / name).read_bytes())
    (scenes / "out" / "s.png").write_bytes((lab / "tex.png").read_bytes())
    scene = (lab / "s.toml").read_text(encoding="utf-8")
    (scenes / "s.toml").write_text(scene.replace('"tex.png"', '"out/s.png"'), encoding="utf-8")
    (scenes / "t.toml").write_text(scene, encoding="utf-8")
    before = digests(lab)
    run = run_fxcompat(["render", "scenes", "-o", "scenes/out", "--jobs", "2", "-q"], lab)
    handled(run)
    # (the progress line shows paths under the folder given)
    assert "cannot write 'out/s.png': it is an input of this run (a texture file," in run.stdout
    assert (scenes / "out" / "t.png").is_file()
    unchanged(before, lab)
