"""The `fxcompat` command as a user runs it: output files, exit codes, and error messages."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from tests.conftest import ROOT

EFFECT = ROOT / "effects" / "NormalMap.fx"
TEXTURES = ROOT / "textures"


def run(*args: str | Path, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run(
        [sys.executable, "-m", "fxcompat", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        check=False,
        timeout=120,
    )


def test_translate_prints_both_stages_and_the_adaptations() -> None:
    result = run("translate", EFFECT)
    assert result.returncode == 0, result.stderr
    assert "// ===== NormalMapping.Pass0.vert\n#version 330 core" in result.stdout
    assert "// ===== NormalMapping.Pass0.frag" in result.stdout
    assert "local 'reflect' renamed to 'reflect_'" in result.stdout
    assert "warning X3206: implicit truncation" in result.stderr


def test_translate_writes_glsl_interface_and_adaptations(tmp_path: Path) -> None:
    result = run("translate", EFFECT, "-o", tmp_path / "glsl")
    assert result.returncode == 0, result.stderr
    names = sorted(p.name for p in (tmp_path / "glsl").iterdir())
    assert names == [
        "NormalMapping.Pass0.frag",
        "NormalMapping.Pass0.vert",
        "adaptations.txt",
        "interface.json",
    ]
    interface = json.loads((tmp_path / "glsl" / "interface.json").read_text())
    pass0 = interface["NormalMapping.Pass0"]
    assert [a["semantic"] for a in pass0["attributes"]] == [
        "POSITION0",
        "TEXCOORD0",
        "NORMAL0",
        "BINORMAL0",
        "TANGENT0",
    ]
    assert {s["sampler"]: s["texture"] for s in pass0["samplers"]} == {
        "ColorMapSampler": "ColorMap",
        "NormalMapSampler": "NormalMap",
    }


def test_translate_with_the_d3d9_half_pixel_offset_says_so() -> None:
    result = run("translate", EFFECT, "--d3d9-half-pixel")
    assert result.returncode == 0, result.stderr
    assert "uniform vec2 fx_half_pixel;" in result.stdout
    assert "+ vec4(fx_half_pixel * fx_position.w, 0.0, 0.0);" in result.stdout
    assert "D3D9's half-pixel offset emulated" in result.stdout
    assert "fx_half_pixel" not in run("translate", EFFECT).stdout


def test_translate_stage_dump_shows_the_parse_tree() -> None:
    result = run("translate", EFFECT, "--stage", "parse")
    assert result.returncode == 0
    assert "FunctionDecl" in result.stdout and "name: 'PixelShaderFunction'" in result.stdout


def test_render_writes_the_png(tmp_path: Path) -> None:
    out = tmp_path / "NormalMap.png"
    result = run(
        "render",
        EFFECT,
        "--model",
        ROOT / "models" / "sphere.obj",
        "--texture",
        f"ColorMap={TEXTURES / 'brick_color.png'}",
        "--texture",
        f"NormalMap={TEXTURES / 'brick_normal.png'}",
        "--set",
        "AmbientIntensity=0.2",
        "--size",
        "96x64",
        "-o",
        out,
    )
    assert result.returncode == 0, result.stderr
    image = np.asarray(Image.open(out))
    assert image.shape == (64, 96, 4)
    centre, corner = image[32, 48, :3].astype(int), image[0, 0, :3].astype(int)
    assert tuple(corner) == (100, 149, 237)  # XNA's CornflowerBlue background
    assert np.abs(centre - corner).sum() > 60  # the sphere covers the centre


@pytest.mark.parametrize("level", ["10", "fast"])
def test_a_bad_png_compression_is_a_usage_error(tmp_path: Path, level: str) -> None:
    out = tmp_path / "out.png"
    result = run("render", EFFECT, "--png-compression", level, "-o", out)
    assert result.returncode == 2  # argparse's usage error, before anything is drawn
    last = result.stderr.splitlines()[-1]
    assert last == (
        "fxcompat render: error: argument --png-compression: expected a whole number 0-9 "
        f"(0: no compression, 9: the smallest file), not {level!r}"
    )
    assert not out.exists()


WARNED_FX = """\
float4 VS(float4 p : POSITION0) : POSITION0 { return p; }
float4 PS() : COLOR0 { float3 c = float4(1, 0.5, 0, 1); return float4(c, 1); }
technique T
{
    pass P0
    {
        FogEnable = true;
        VertexShader = compile vs_2_0 VS();
        PixelShader = compile ps_2_0 PS();
    }
}
"""
# What each command reports of WARNED_FX: the compiler's truncation, the runtime's render
# state it does not apply (made when the effect is bound), and a render's diagnosis.
TRUNCATION = "warn.fx(2,35): warning X3206: implicit truncation of vector type"
FOG = "warn.fx(7,9): warning E0001: render state 'FogEnable' is not applied yet"
CONSTANT = "warn.fx(9,23): warning E0004: the colour output is constant"


def warning_lines(text: str) -> list[str]:
    return [line for line in text.splitlines() if ": warning " in line]


def test_each_warning_is_printed_once(tmp_path: Path) -> None:
    (tmp_path / "warn.fx").write_text(WARNED_FX)
    (tmp_path / "warn.toml").write_text('effect = "warn.fx"\n[[model]]\npath = "quad"\n')
    expected = {
        ("render", "warn.fx", "--model", "quad", "--size", "8x8", "-o", "a.png"): [
            TRUNCATION,
            FOG,
            CONSTANT,
        ],
        ("render", "warn.toml", "--size", "8x8", "-o", "b.png"): [TRUNCATION, FOG, CONSTANT],
        ("check", "warn.fx"): [TRUNCATION, FOG],
        ("translate", "warn.fx", "-o", "glsl"): [TRUNCATION],
    }
    for command, starts in expected.items():
        result = run(*command, cwd=tmp_path)
        assert result.returncode == 0, result.stderr
        lines = warning_lines(result.stderr + result.stdout)
        assert len(lines) == len(starts), (command, lines)
        assert all(line.startswith(start) for line, start in zip(lines, starts, strict=True))
    # A folder of scenes lists each in the summary, once.
    (tmp_path / "scenes").mkdir()
    for name in ("warn.fx", "warn.toml"):
        (tmp_path / "scenes" / name).write_text((tmp_path / name).read_text())
    result = run("render", "scenes", "-o", "out", "--jobs", "1", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    (row,) = json.loads((tmp_path / "out" / "summary.json").read_text())["files"]
    codes = [d["code"] for d in row["diagnostics"]]
    assert codes == ["X3206", "E0001", "E0004"], row["diagnostics"]


def test_the_normal_map_command_prints_each_warning_once(tmp_path: Path) -> None:
    # The lecture's effect truncates vectors and matrices in ten places (X3206).
    result = run(
        "render",
        EFFECT,
        "--model",
        ROOT / "models" / "sphere.obj",
        "--texture",
        f"ColorMap={TEXTURES / 'brick_color.png'}",
        "--texture",
        f"NormalMap={TEXTURES / 'brick_normal.png'}",
        "--size",
        "32x32",
        "-o",
        tmp_path / "x.png",
    )
    assert result.returncode == 0, result.stderr
    lines = warning_lines(result.stderr)
    assert len(lines) == len(set(lines)) == 10, lines
    assert all("warning X3206: implicit truncation" in line for line in lines)


SYNTAX_ERROR_FX = """\
float4x4 World;
float4 PS() : COLOR0
{
    float4 c = float4(1, 0, 0, 1)
    return c;
}
"""


def test_syntax_error_is_located_with_caret_and_no_traceback(tmp_path: Path) -> None:
    bad = tmp_path / "broken.fx"
    bad.write_text(SYNTAX_ERROR_FX)
    out = tmp_path / "out.png"
    result = run("render", bad, "--model", "sphere", "-o", out)
    assert result.returncode == 1
    lines = result.stderr.splitlines()
    assert lines[0].startswith(f"{bad}(5,5): error X3000: syntax error: unexpected 'return'")
    assert lines[1].strip() == "return c;"
    assert lines[2].strip() == "^~~~~~"
    assert "Traceback" not in result.stderr
    assert not out.exists()


def test_undeclared_identifier_is_x3004(tmp_path: Path) -> None:
    bad = tmp_path / "undeclared.fx"
    bad.write_text(
        "float4 PS() : COLOR0 { return Colour; }\n"
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n"
    )
    result = run("translate", bad)
    assert result.returncode == 1
    assert f"{bad}(1,31): error X3004: undeclared identifier 'Colour'" in result.stderr


@pytest.mark.parametrize(
    "option, message",
    [
        (("--model", "missing.obj"), "missing.obj"),
        (("--model", "sphere", "--texture", "ColorMap=missing.png"), "missing.png"),
    ],
)
def test_missing_model_or_texture_is_a_one_line_error(
    tmp_path: Path, option: tuple[str, ...], message: str
) -> None:
    out = tmp_path / "out.png"
    result = run("render", EFFECT, *option, "-o", out)
    assert result.returncode == 1
    error_lines = [line for line in result.stderr.splitlines() if "error" in line]
    assert len(error_lines) == 1 and message in error_lines[0]
    assert "Traceback" not in result.stderr
    assert not out.exists()


def test_unknown_parameter_in_set_names_it(tmp_path: Path) -> None:
    result = run(
        "render", EFFECT, "--model", "sphere", "--set", "Ambient=1", "-o", tmp_path / "x.png"
    )
    assert result.returncode == 1
    assert "no parameter 'Ambient'" in result.stderr


# ---- render options: the quad, npy output, --set, --params, scene files ------------------------

VALUES_FX = """\
bool Flag = false;
float4x4 M;
float4 Offset = float4(0, 0, 0, 0);
struct VSOut { float4 Position : POSITION0; float2 UV : TEXCOORD0; };
VSOut VS(float4 position : POSITION0, float2 uv : TEXCOORD0)
{
    VSOut output;
    output.Position = position;
    output.UV = uv;
    return output;
}
float4 PS(VSOut input) : COLOR0
{
    if (Flag)
        return mul(float4(0, 1, 0, 0), M);  // the second HLSL row of M
    return float4(input.UV, 0, 1) + Offset;
}
technique Values
{
    pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }
}
"""

SIDE = 32


@pytest.fixture()
def values_fx(tmp_path: Path) -> Path:
    path = tmp_path / "values.fx"
    path.write_text(VALUES_FX)
    return path


def render_npy(fx: Path, out: Path, *options: str | Path) -> np.ndarray:
    result = run("render", fx, "--model", "quad", "--size", f"{SIDE}x{SIDE}", *options, "-o", out)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == str(out)
    return np.load(out)


def test_quad_to_npy_covers_the_target_top_row_first_and_unclamped(
    tmp_path: Path, values_fx: Path
) -> None:
    # A .npy output means the RGBA32F target: shader values above 1 survive, row 0 is the top,
    # and UV (0, 0) is the top-left pixel of the full-screen quad.
    image = render_npy(values_fx, tmp_path / "uv.npy", "--set", "Offset=0,0,2.5,0.5")
    assert image.shape == (SIDE, SIDE, 4) and image.dtype == np.float32
    centre = (np.arange(SIDE) + 0.5) / SIDE
    np.testing.assert_allclose(image[..., 0], np.broadcast_to(centre, (SIDE, SIDE)), atol=1e-5)
    np.testing.assert_allclose(
        image[..., 1], np.broadcast_to(centre[:, None], (SIDE, SIDE)), atol=1e-5
    )
    np.testing.assert_array_equal(image[..., 2], 2.5)
    np.testing.assert_array_equal(image[..., 3], 1.0)  # made opaque, as the PNG is
    kept = render_npy(
        values_fx,
        tmp_path / "kept.bin",
        "--format",
        "npy",
        "--keep-alpha",
        "--set",
        "Offset=0,0,0,0.5",
    )
    np.testing.assert_array_equal(kept[..., 3], 1.5)


MATRIX = [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]]


def test_set_takes_true_false_and_a_matrix_row_after_row(tmp_path: Path, values_fx: Path) -> None:
    flat = ",".join(str(v) for row in MATRIX for v in row)
    on = render_npy(
        values_fx, tmp_path / "on.npy", "--keep-alpha", "--set", "Flag=true", "--set", f"M={flat}"
    )
    np.testing.assert_array_equal(on[0, 0], [5, 6, 7, 8])  # HLSL row 1 = XNA's M21..M24
    off = render_npy(values_fx, tmp_path / "off.npy", "--set", "Flag=false", "--set", f"M={flat}")
    np.testing.assert_array_equal(off[0, 0, 2:], [0, 1])


def test_params_file_sets_many_values_and_set_wins_over_it(tmp_path: Path, values_fx: Path) -> None:
    params = tmp_path / "params.json"
    params.write_text(json.dumps({"Flag": True, "M": MATRIX, "Offset": [0, 0, 0.5, 0]}))
    image = render_npy(values_fx, tmp_path / "a.npy", "--keep-alpha", "--params", params)
    np.testing.assert_array_equal(image[SIDE - 1, SIDE - 1], [5, 6, 7, 8])
    image = render_npy(values_fx, tmp_path / "b.npy", "--params", params, "--set", "Flag=false")
    np.testing.assert_array_equal(image[0, 0, 2], 0.5)


@pytest.mark.parametrize(
    "text, where, message",
    [
        ('{"Flag": true,\n "M": [1, 2}', "(2,12)", "the parameter file is not valid JSON"),
        ('{"Flag": true,\n "M": "rows"}', "(2,2)", "'M' must be a number, true/false"),
        ('{"Flag": true,\n  "Ofset": 1}', "(2,3)", "the effect has no parameter 'Ofset'"),
        ('{"Flag": true,\n "M": [1, 2]}', "(2,2)", "'M' is a float4x4: it takes 16 numbers"),
    ],
)
def test_a_bad_params_file_is_located_and_nothing_is_written(
    tmp_path: Path, values_fx: Path, text: str, where: str, message: str
) -> None:
    params = tmp_path / "params.json"
    params.write_text(text)
    out = tmp_path / "out.npy"
    result = run("render", values_fx, "--model", "quad", "--params", params, "-o", out)
    assert result.returncode == 1
    first = result.stderr.splitlines()[0]
    assert first.startswith(f"{params}{where}: error ") and message in first, first
    assert not out.exists()


def test_render_a_scene_file(tmp_path: Path, values_fx: Path) -> None:
    (tmp_path / "lab.toml").write_text(
        'effect = "values.fx"\n[output]\nsize = [8, 4]\n[[model]]\npath = "quad"\n'
        "[parameters]\nOffset = [0, 0, 1, 0]\n"
    )
    result = run("render", "lab.toml", "-o", "out/lab.png", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    image = np.asarray(Image.open(tmp_path / "out" / "lab.png"))
    assert image.shape == (4, 8, 4)
    assert tuple(image[0, 0]) == (16, 32, 255, 255)  # UV (1/16, 1/8) of the first pixel, blue 1


def test_a_scene_mistake_exits_1_with_the_located_message(tmp_path: Path, values_fx: Path) -> None:
    scene = tmp_path / "lab.toml"
    scene.write_text('effect = "values.fx"\n[[model]]\npath = "quad"\nsize = [8, 8]\n')
    out = tmp_path / "out.png"
    result = run("render", scene, "-o", out)
    assert result.returncode == 1
    lines = result.stderr.splitlines()
    assert lines[0].startswith(f"{scene}(4,1): error E0300: unknown key 'size' in [[model]] #1")
    assert lines[1:] == ["    size = [8, 8]", "    ^~~~"]
    assert "Traceback" not in result.stderr
    assert not out.exists()


def test_render_strict_needs_a_model(tmp_path: Path, values_fx: Path) -> None:
    result = run("render", values_fx, "--strict", "-o", tmp_path / "out.png")
    assert result.returncode == 1
    assert "render --strict needs --model" in result.stderr


def test_render_without_an_effect_draws_basic_effect(tmp_path: Path) -> None:
    out = tmp_path / "basic.png"
    result = run("render", "--model", "sphere", "--size", "24x24", "-o", out)
    assert result.returncode == 0, result.stderr
    image = np.asarray(Image.open(out))
    assert tuple(image[0, 0, :3]) == (100, 149, 237)
    assert image[12, 12, :3].min() > 150  # the sphere, lit by EnableDefaultLighting's rig


def test_processor_options_change_the_model(tmp_path: Path, values_fx: Path) -> None:
    # The quad's positions are clip space here (the VS uses them as they are): Scale = 0.5
    # leaves the outer quarter of the target clear.
    image = render_npy(values_fx, tmp_path / "half.npy", "--processor", "Scale=0.5")
    np.testing.assert_allclose(image[0, 0], [0.392, 0.584, 0.929, 1.0], atol=1e-3)
    np.testing.assert_allclose(image[SIDE // 2, SIDE // 2, :2], [0.5 + 1 / SIDE] * 2, atol=1e-5)
    swapped = render_npy(
        values_fx,
        tmp_path / "swapped.npy",
        *("--processor", "SwapWindingOrder=True", "--processor", "Scale=0.5"),
    )
    np.testing.assert_allclose(swapped[SIDE // 2, SIDE // 2], [0.392, 0.584, 0.929, 1.0], atol=1e-3)


@pytest.mark.parametrize(
    ("item", "phrase"),
    [
        ("Scael=2", "--processor: unknown ModelProcessor property 'Scael' (did you mean 'Scale'?)"),
        ("generate_tangent_frames=true", "(did you mean 'GenerateTangentFrames'?)"),
        ("Scale=big", "--processor Scale must be a finite number other than 0, not 'big'"),
        ("ColorKeyColor=255,0,255", "must be [r, g, b, a], four whole numbers from 0 to 255"),
        ("GenerateMipmaps=yes", "--processor GenerateMipmaps must be true or false, not 'yes'"),
        ("Scale", "expected NAME=VALUE, got 'Scale'"),
    ],
)
def test_a_wrong_processor_option_is_one_line_and_nothing_is_written(
    tmp_path: Path, values_fx: Path, item: str, phrase: str
) -> None:
    out = tmp_path / "out.png"
    result = run("render", values_fx, "--model", "quad", "--processor", item, "-o", out)
    assert result.returncode == 1
    assert phrase in result.stderr and "Traceback" not in result.stderr
    assert not out.exists()


def test_processor_options_cannot_be_given_with_a_scene(tmp_path: Path, values_fx: Path) -> None:
    (tmp_path / "lab.toml").write_text('effect = "values.fx"\n[[model]]\npath = "quad"\n')
    result = run("render", "lab.toml", "--processor", "Scale=2", "-o", "x.png", cwd=tmp_path)
    assert result.returncode == 1
    assert "--processor cannot be used with a scene file" in result.stderr


def test_compare_is_a_subcommand_with_its_exit_codes(tmp_path: Path) -> None:
    from PIL import Image

    from fxcompat.cli import main

    black = np.zeros((4, 4, 4), np.uint8)
    black[..., 3] = 255
    grey = black.copy()
    grey[1, 2, :3] = 40  # one pixel 40/255 off
    for name, pixels in (("a.png", black), ("b.png", grey)):
        Image.fromarray(pixels, "RGBA").save(tmp_path / name)
    a, b = str(tmp_path / "a.png"), str(tmp_path / "b.png")
    assert main(["compare", a, a]) == 0
    assert main(["compare", a, b, "--diff", str(tmp_path / "diff.png")]) == 1
    assert (tmp_path / "diff.png").is_file()
    assert main(["compare", a, b, "--tolerance", "41"]) == 0
    assert main(["compare", a, str(tmp_path / "missing.png")]) == 2


def test_render_with_the_reference_renderer_agrees_with_gl(tmp_path: Path) -> None:
    from fxcompat.cli import main
    from fxcompat.compare import compare_images, load_image

    common = [
        "render", str(ROOT / "effects" / "NormalMap.fx"), "--model", "sphere", "--size", "64x64",
        "--texture", f"ColorMap={ROOT / 'textures' / 'brick_color.png'}",
        "--texture", f"NormalMap={ROOT / 'textures' / 'brick_normal.png'}",
    ]  # fmt: skip
    assert main([*common, "-o", str(tmp_path / "gl.png")]) == 0
    assert main([*common, "--renderer", "reference", "-o", str(tmp_path / "ref.png")]) == 0
    result = compare_images(
        load_image(tmp_path / "gl.png"), load_image(tmp_path / "ref.png"), 4 / 255
    )
    assert result.mean_error <= 0.5 / 255 and result.over_share <= 0.001
    assert (
        main([*common, "--renderer", "reference", "--msaa", "4", "-o", str(tmp_path / "m.png")])
        == 1
    )
    assert not (tmp_path / "m.png").exists()


# ---- a CLI that helps: help text, missing paths, hints, warnings, examples --------------------


def _subparsers() -> dict[str, Any]:
    import argparse

    from fxcompat.cli import _parser

    parser = _parser()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    raise AssertionError("fxcompat has no subcommands")


def test_every_option_has_help_and_every_subcommand_an_example_and_its_exit_codes() -> None:
    undocumented = []
    for name, sub in _subparsers().items():
        for action in sub._actions:
            if not action.help:
                undocumented.append(f"{name} {'/'.join(action.option_strings) or action.dest}")
        text = sub.format_help()
        examples = text.rpartition("\nexample")[2]  # the epilog's "examples:" / "example:"
        assert f"fxcompat {name} " in examples, name
        assert "exit status: 0" in text, name
    assert not undocumented, "options without help text: " + ", ".join(undocumented)


def test_version_and_help_load_no_stage_of_the_pipeline() -> None:
    probe = (
        "import sys\n"
        "from fxcompat.cli import main\n"
        "for argv in (['--version'], ['render', '--help']):\n"
        "    try:\n"
        "        main(argv)\n"
        "    except SystemExit:\n"
        "        pass\n"
        "heavy = ('numpy', 'lark', 'moderngl', 'fxcompat.parse', 'fxcompat.runtime')\n"
        "print('loaded:', [m for m in heavy if m in sys.modules])\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT, check=False
    )
    assert result.returncode == 0, result.stderr
    assert "fxcompat 0.1.0" in result.stdout
    assert "loaded: []" in result.stdout


@pytest.mark.parametrize(
    "argv",
    [
        ["render", "labs/", "--jobs", "2", "-o", "x"],
        ["render", "nosuchdir/", "-o", "x"],
        ["translate", "labs/", "-o", "x"],
        ["check", "labs/"],
    ],
)
def test_a_missing_input_folder_is_named_as_missing(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    argv: list[str],
) -> None:
    from fxcompat.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(argv) == 1
    error = capsys.readouterr().err
    assert f"{argv[1].rstrip('/')!r} does not exist" in error
    assert "--model" not in error and "single file" not in error


def test_the_users_missing_model_is_reported_before_anything_else(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from fxcompat.cli import main

    (tmp_path / "sphere.obj").write_text("v 0 0 0\n")
    assert main(["render", "--model", str(tmp_path / "spere.obj"), "-o", "x.png"]) == 1
    error = capsys.readouterr().err
    assert (
        "the model" in error and "spere.obj' does not exist (did you mean 'sphere.obj'?)" in error
    )
    assert "BasicEffect" not in error


SHINY_FX = """\
float Shininess = 8;
float4 PS() : COLOR0 { return Shininess / 16; }
technique Glossy { pass P0 { PixelShader = compile ps_2_0 PS(); } }
technique Matte { pass P0 { PixelShader = compile ps_2_0 PS(); } }
"""


@pytest.mark.parametrize(
    "option, hint",
    [
        (["--set", "Shinyness=2"], "no parameter 'Shinyness' (did you mean 'Shininess'?)"),
        (["--technique", "glossy"], "no technique 'glossy' (did you mean 'Glossy'?)"),
    ],
)
def test_a_misspelt_parameter_or_technique_gets_the_closest_name(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], option: list[str], hint: str
) -> None:
    from fxcompat.cli import main

    fx = tmp_path / "shiny.fx"
    fx.write_text(SHINY_FX)
    out = tmp_path / "out.png"
    assert main(["render", str(fx), "--model", "quad", *option, "-o", str(out)]) == 1
    assert hint in capsys.readouterr().err
    assert not out.exists()


def test_w_error_fails_on_a_warning_and_writes_nothing(tmp_path: Path) -> None:
    result = run("translate", EFFECT, "-W", "error", "-o", tmp_path / "glsl")
    assert result.returncode == 1
    assert "error X3206: implicit truncation" in result.stderr and "[-W error]" in result.stderr
    assert not (tmp_path / "glsl").exists()
    image = tmp_path / "x.png"
    result = run("render", EFFECT, "--model", "sphere", "-W", "error", "-o", image)
    assert result.returncode == 1 and not image.exists()


def test_warnings_can_be_dropped_by_code_or_all_and_quiet_prints_only_what_was_asked(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from fxcompat.cli import main

    assert main(["translate", str(EFFECT), "-W", "ignore:X3206"]) == 0
    printed = capsys.readouterr()
    assert "X3206" not in printed.err and "#version 330 core" in printed.out
    assert main(["translate", str(EFFECT), "--no-warnings", "-o", str(tmp_path / "a")]) == 0
    printed = capsys.readouterr()
    assert printed.err == "" and "NormalMapping.Pass0.vert" in printed.out
    assert main(["translate", str(EFFECT), "-q", "-o", str(tmp_path / "b")]) == 0
    assert capsys.readouterr() == ("", "")
    assert (tmp_path / "b" / "NormalMapping.Pass0.frag").exists()
    assert main(["check", str(EFFECT), "-q", "-W", "error:X3206"]) == 1  # quiet keeps errors
    printed = capsys.readouterr()
    assert "error X3206" in printed.out and "checked 1 file" not in printed.out


def test_a_bad_w_option_names_the_choices_and_the_closest_code(
    capsys: pytest.CaptureFixture[str],
) -> None:
    from fxcompat.cli import main

    assert main(["translate", str(EFFECT), "-W", "ignore:X3026"]) == 1
    assert "no diagnostic code 'X3026' (did you mean 'X3206'?)" in capsys.readouterr().err
    assert main(["translate", str(EFFECT), "-W", "werror"]) == 1
    assert "the action must be one of default, ignore, error" in capsys.readouterr().err


def test_examples_copies_the_shipped_files_and_they_render_from_there(tmp_path: Path) -> None:
    lab = tmp_path / "lab"
    result = run("examples", lab)
    assert result.returncode == 0, result.stderr
    for name in ("effects/NormalMap.fx", "models/sphere.obj", "textures/brick_normal.png"):
        assert (lab / name).is_file(), name
    out = tmp_path / "normalmap.png"
    result = run("render", "scenes/NormalMap.toml", "--size", "64x64", "-o", out, cwd=lab)
    assert result.returncode == 0, result.stderr
    assert np.asarray(Image.open(out)).shape == (64, 64, 4)
    (lab / "effects" / "NormalMap.fx").write_text("// a student's edit\n")
    again = run("examples", lab)
    assert again.returncode == 1 and "already exist" in again.stderr
    assert (lab / "effects" / "NormalMap.fx").read_text() == "// a student's edit\n"
    assert run("examples", lab, "--force").returncode == 0
    assert "technique" in (lab / "effects" / "NormalMap.fx").read_text()


def test_the_built_in_torus_shows_its_hole_whole_to_the_default_camera(
    tmp_path: Path,
) -> None:
    from fxcompat.cli import main

    out = tmp_path / "torus.png"
    assert main(["render", "--model", "torus", "--size", "128x128", "-o", str(out)]) == 0
    image = np.asarray(Image.open(out))[..., :3].astype(int)
    background = (100, 149, 237)
    assert tuple(image[64, 64]) == background  # the hole, in the middle
    border = np.concatenate([image[0], image[-1], image[:, 0], image[:, -1]])
    assert all(tuple(p) == background for p in border)  # the whole ring is in view
    ring = image[64, 8:40]  # left of the hole: the ring itself
    assert sum(tuple(p) != background for p in ring) > 20
