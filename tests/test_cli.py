"""The `fxcompat` command as a user runs it: output files, exit codes, and error messages."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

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
