"""Hostile content and sizes: decompression bombs, render sizes past what the driver or memory
holds, arrays too large for a shader, and broken or huge OBJ files. Each case runs under the
harness's 2 GiB address-space limit (the point, for the bombs) and must end in a plain,
named error: no traceback, no library's words."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

from fxcompat.content.objtext import MAX_OBJ_BYTES
from tests.hostile.harness import LOCATED, Run, handled, located, run_fxcompat

TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
# Library words that once reached the user from a broken OBJ.
LIBRARY_WORDS = ("out of bounds", "No module named", "axis 0", "unmatched data")


def bomb_png(path: Path, width: int, height: int) -> Path:
    """A PNG whose header claims width x height RGBA pixels, with a few rows of zeros
    compressed after it: a few KiB on disk, gigabytes decoded."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)

    packer = zlib.compressobj(9)
    row = b"\0" * (1 + 4 * width)
    data = b"".join(packer.compress(row) for _ in range(8)) + packer.flush()
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", data)
    path.write_bytes(png + chunk(b"IEND", b""))
    return path


def scene(folder: Path, text: str, name: str = "scene.toml") -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


# ---- decompression bombs ------------------------------------------------------------------------


def test_a_9400_square_png_is_refused_from_its_header(tmp_path: Path) -> None:
    bomb = bomb_png(tmp_path / "bomb.png", 9400, 9400)
    assert bomb.stat().st_size < 16 << 10
    scene(tmp_path, '[[model]]\npath = "quad"\n[textures]\nTexture = "bomb.png"\n')
    run = run_fxcompat(["render", "scene.toml", "-o", "out.png"], tmp_path)
    handled(run)
    located(run)
    assert "scene.toml(4,1): error E0101: cannot load texture" in run.stderr
    assert "'bomb.png'" in run.stderr and "9400x9400" in run.stderr
    assert not (tmp_path / "out.png").exists()


def test_a_30000_square_png_is_not_a_decompression_bomb_traceback(tmp_path: Path) -> None:
    bomb_png(tmp_path / "huge.png", 30000, 30000)
    run = run_fxcompat(["render", "--texture", "Texture=huge.png", "-o", "o.png"], tmp_path)
    handled(run)
    assert "error E0101: cannot load texture 'huge.png'" in run.stderr
    assert "30000x30000" in run.stderr
    assert "DecompressionBomb" not in run.stderr


def test_a_render_loads_at_most_four_textures_at_the_limit_in_all(tmp_path: Path) -> None:
    names = [f"T{i}" for i in range(5)]
    samplers = "".join(
        f"texture {n}; sampler S{n} = sampler_state {{ Texture = <{n}>; }};\n" for n in names
    )
    total = " + ".join(f"tex2D(S{n}, uv)" for n in names)
    (tmp_path / "five.fx").write_text(
        f"{samplers}float4 PS(float2 uv : TEXCOORD0) : COLOR0 {{ return {total}; }}\n"
        "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n",
        encoding="utf-8",
    )
    for name in names:
        bomb_png(tmp_path / f"{name}.png", 2048, 2048)
    listed = "".join(f'{n} = "{n}.png"\n' for n in names)
    scene(tmp_path, f'effect = "five.fx"\n[[model]]\npath = "quad"\n[textures]\n{listed}')
    run = run_fxcompat(["render", "scene.toml", "-o", "out.png"], tmp_path)
    handled(run)
    located(run)
    assert "scene.toml(9,1): error E0101: with texture 'T4' the render's textures hold" in (
        run.stderr
    )


def test_a_texture_at_the_limit_still_loads(tmp_path: Path) -> None:
    bomb_png(tmp_path / "edge.png", 2048, 2048)  # rows past the data decode as missing
    args = ["render", "--texture", "Texture=edge.png", "--size", "16x16", "-o", "o.png"]
    run = run_fxcompat(args, tmp_path)
    # Truncated image data is a broken file, said in one line; what matters is that the
    # limit let it through to decoding, and that nothing ran out of memory.
    handled(run, ok=(0, 1))
    assert "its header says" not in run.stderr


# ---- render sizes -------------------------------------------------------------------------------


def test_a_16384_square_npy_render_is_refused_with_its_size(tmp_path: Path) -> None:
    args = ["render", "--size", "16384x16384", "--format", "npy", "-o", "big.npy"]
    run = run_fxcompat(args, tmp_path)
    handled(run)
    assert "error E0300: a 16384x16384 RGBA32F render needs" in run.stderr
    assert "fxcompat renders at most 512 MiB" in run.stderr
    assert not (tmp_path / "big.npy").exists()


def test_a_scene_too_large_to_render_is_located_at_its_size(tmp_path: Path) -> None:
    text = '[output]\nsize = [16384, 16384]\nformat = "npy"\n[[model]]\npath = "sphere"\n'
    scene(tmp_path, text)
    run = run_fxcompat(["render", "scene.toml", "-o", "big.npy"], tmp_path)
    handled(run)
    located(run)
    assert "scene.toml(2,1): error E0300: a 16384x16384 RGBA32F render" in run.stderr


def test_msaa_16_with_npy_renders_with_what_the_driver_has(tmp_path: Path) -> None:
    run = run_fxcompat(["render", "--msaa", "16", "--format", "npy", "-o", "o.npy"], tmp_path)
    handled(run, ok=(0,))
    image = np.load(tmp_path / "o.npy")
    assert image.shape == (512, 512, 4) and image.dtype == np.float32
    if "GL_MAX_SAMPLES" in run.stderr:  # a driver with fewer than 16 says what it used
        assert "16 samples per pixel asked for" in run.stderr


# ---- arrays too large for a shader -------------------------------------------------------------

BIG_ARRAY = """\
float4 big[2000000000];
float4 PS() : COLOR0 { return big[1]; }
technique T { pass P { PixelShader = compile ps_3_0 PS(); } }
"""
# Each array within fxc's 65536 elements per dimension, 2^32 float4 in all.
BIG_STRUCT = """\
struct Row { float4 cells[65536]; };
Row grid[65536];
float4 PS() : COLOR0 { return grid[1].cells[2]; }
technique T { pass P { PixelShader = compile ps_3_0 PS(); } }
"""


def check_and_render(tmp_path: Path, text: str) -> list[Run]:
    """`check` and `render` of the effect `text`, each handled with a located error (check
    prints its report on stdout)."""
    (tmp_path / "big.fx").write_text(text, encoding="utf-8")
    check = run_fxcompat(["check", "big.fx"], tmp_path)
    render = run_fxcompat(["render", "big.fx", "--model", "quad", "-o", "o.png"], tmp_path)
    for run in (check, render):
        handled(run)
    assert LOCATED.search(check.stdout), check.stdout
    located(render)
    return [check, render]


def test_a_two_billion_element_parameter_is_refused_by_check_and_render(tmp_path: Path) -> None:
    for run in check_and_render(tmp_path, BIG_ARRAY):
        assert "big.fx(1,12): error X3059: array dimension must be between 1 and 65536" in (
            run.stdout + run.stderr
        )


def test_an_array_of_large_structs_is_refused_for_its_total_size(tmp_path: Path) -> None:
    for run in check_and_render(tmp_path, BIG_STRUCT):
        output = run.stdout + run.stderr
        assert "big.fx(2,10): error X3059: 'Row[65536]' holds 17179869184 components" in output
    assert not (tmp_path / "o.png").exists()


# ---- OBJ ---------------------------------------------------------------------------------------


def render_obj(tmp_path: Path, text: str | bytes, name: str = "m.obj") -> Run:
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return run_fxcompat(["render", "--model", name, "--size", "16x16", "-o", "o.png"], tmp_path)


def no_library_words(run: Run) -> None:
    for words in LIBRARY_WORDS:
        assert words not in run.stderr, run.stderr


def test_an_obj_face_index_0_is_refused(tmp_path: Path) -> None:
    run = render_obj(tmp_path, TRIANGLE + "f 0 1 2\n")
    handled(run)
    located(run)
    assert "m.obj(4,3): error E0100: v index 0 names no element: OBJ indices count from 1" in (
        run.stderr
    )


def test_an_obj_face_index_out_of_range_is_refused_in_own_words(tmp_path: Path) -> None:
    run = render_obj(tmp_path, TRIANGLE + "f 1 2 98\n")
    handled(run)
    located(run)
    no_library_words(run)
    assert "m.obj(4,7): error E0100: v index 98 is out of range: the file has 3 'v' lines" in (
        run.stderr
    )


def test_an_obj_face_index_beyond_64_bits_is_out_of_range_not_a_traceback(
    tmp_path: Path,
) -> None:
    # found by tests/input_fuzzing.py: numpy's int64 conversion overflowed
    run = render_obj(tmp_path, TRIANGLE + "f 1 2 " + "4" * 51 + "\n")
    handled(run)
    located(run)
    assert "v index 44444444444444444444... (51 digits) is out of range" in run.stderr


def test_obj_garbage_numbers_are_located(tmp_path: Path) -> None:
    for text, where in (
        ("v 0 0 0\nv 1 zz 0\nv 0 1 0\nf 1 2 3\n", "m.obj(2,5): error E0100: 'zz' is not a number"),
        (TRIANGLE + "f 1 2 3x\n", "m.obj(4,7): error E0100: the v index '3x' is not a whole"),
        ("v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "m.obj(1,3): error E0100: '1e999' is not"),
    ):
        run = render_obj(tmp_path, text)
        handled(run)
        located(run)
        no_library_words(run)
        assert where in run.stderr


def test_an_obj_in_a_windows_code_page_loads(tmp_path: Path) -> None:
    # Latin-1 bytes once sent trimesh looking for a charset detector it does not have.
    run = render_obj(tmp_path, (TRIANGLE + "# caf\xe9\nf 1 2 3\n").encode("latin-1"))
    handled(run, ok=(0,))
    no_library_words(run)


def test_an_obj_over_the_byte_limit_is_refused_before_reading(tmp_path: Path) -> None:
    path = tmp_path / "huge.obj"
    with path.open("wb") as file:  # sparse: no time or disk spent on the bytes
        file.write(TRIANGLE.encode())
        file.truncate(MAX_OBJ_BYTES + 1)
    run = run_fxcompat(["render", "--model", "huge.obj", "-o", "o.png"], tmp_path)
    handled(run)
    assert f"fxcompat reads OBJ files of at most {MAX_OBJ_BYTES >> 20} MiB" in run.stderr


def test_other_model_formats_fail_in_a_plain_sentence(tmp_path: Path) -> None:
    damaged = render_obj(tmp_path, b"ply\nformat binary_little_endian 1.0\nelement", "m.ply")
    handled(damaged)
    assert "cannot load model 'm.ply': it cannot be read as a .ply file" in damaged.stderr
    for suffix in ("fbx", "zip"):  # an archive would be unpacked unchecked: not a model
        unknown = render_obj(tmp_path, TRIANGLE, f"m.{suffix}")
        handled(unknown)
        assert f"fxcompat does not read .{suffix} models" in unknown.stderr


def test_valid_obj_forms_load_by_either_check(tmp_path: Path) -> None:
    # CRLF, comments on data lines, negative indices, mixed corner forms and a continuation:
    # all valid OBJ, read without complaint.
    text = (
        "# exported\r\nv 0 0 0\r\nv 1 0 0 # x\r\nv 0 1 0\r\nv 1 1 0\r\nvt 0 0\r\nvt 1 0\r\n"
        "vt 0 1\r\nvn 0 0 1\r\nf 1/1/1 2/2/1 3/3/1\r\nf -3 -1 \\\r\n -2\r\nf 2//1 4//1 3//1\r\n"
    )
    run = render_obj(tmp_path, text)
    handled(run, ok=(0,))
    no_library_words(run)


def test_compare_reads_no_bomb_png_or_npy(tmp_path: Path) -> None:
    """`compare` judges each image's size from its header: a 9400² PNG bomb and a .npy whose
    header claims 30000² pixels are refused unread, naming the size."""
    bomb_png(tmp_path / "bomb.png", 9400, 9400)
    small = tmp_path / "small.png"
    bomb_png(small, 8, 8)
    run = run_fxcompat(["compare", "bomb.png", "small.png"], tmp_path)
    handled(run, ok=(2,))  # compare's status for an input it cannot read
    assert "its header says 9400x9400 pixels" in run.stderr, run.stderr
    with (tmp_path / "huge.npy").open("wb") as stream:
        np.lib.format.write_array_header_1_0(
            stream, {"descr": "<f4", "fortran_order": False, "shape": (30000, 30000, 4)}
        )
    run = run_fxcompat(["compare", "huge.npy", "small.png"], tmp_path)
    handled(run, ok=(2,))  # compare's status for an input it cannot read
    assert "its header says 30000x30000 pixels" in run.stderr, run.stderr
