"""fxcompat's pytest plugin (`fxcompat.testing`) as a lab uses it: a test folder outside the
repository with no conftest, where the fixtures come from the installed entry point alone.

The reference flow: a missing reference fails and says how to make it, `--update-references`
writes `references/<name>.png` beside the test file, a rerun passes, a changed image fails with
the metrics and a heat-map in the test's tmp_path, the `fxcompat_references` ini key moves the
folder. `fxcompat_render` draws as `fxcompat render` does, and a mistake in the effect fails the
lab's test with fxcompat's located message. `-p no:fxcompat` turns the plugin off.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from fxcompat.cli import main
from fxcompat.testing import FxcompatWarning
from tests.effects import PASS_THROUGH_VS, lines, one_pass_technique

pytest_plugins = ["pytester"]

ROOT = Path(__file__).resolve().parent.parent

# A lab's test: the render is an .npy file beside it, so a test here can change it.
LAB_TEST = """
from pathlib import Path

import numpy as np


def test_gradient(assert_matches_reference):
    image = np.load(Path(__file__).with_name("render.npy"))
    assert_matches_reference("lab1/gradient", image)
"""

# A flat colour (Tint) or a texture (Swatch) on whatever model; World, View and Projection are
# the default camera's, or identity on the clip-space quad.
FLAT_FX = """
float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4 Tint = float4(1, 0, 0, 1);
texture2D Swatch;
sampler2D SwatchSampler = sampler_state { Texture = <Swatch>; };

struct VertexOutput { float4 Position : POSITION0; float2 TexCoord : TEXCOORD0; };

VertexOutput Transform(float4 position : POSITION0, float2 uv : TEXCOORD0)
{
    VertexOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.TexCoord = uv;
    return output;
}

float4 Flat() : COLOR0 { return Tint; }
float4 Sampled(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SwatchSampler, uv); }

technique Flat
{
    pass P0 { VertexShader = compile vs_2_0 Transform(); PixelShader = compile ps_2_0 Flat(); }
}

technique Textured
{
    pass P0 { VertexShader = compile vs_2_0 Transform(); PixelShader = compile ps_2_0 Sampled(); }
}
"""

CORNFLOWER_BLUE = [100, 149, 237, 255]


def gradient(change: int = 0) -> np.ndarray:
    image = np.zeros((8, 8, 4), dtype=np.uint8)
    image[..., 0] = np.arange(8) * 30
    image[..., 3] = 255
    image[2, 3, 1] = change
    return image


@pytest.fixture()
def lab(pytester: pytest.Pytester) -> pytest.Pytester:
    """A lab folder (no conftest, no ini) with `test_lab.py` and its render."""
    pytester.makepyfile(test_lab=LAB_TEST)
    np.save(pytester.path / "render.npy", gradient())
    return pytester


def failing(
    pytester: pytest.Pytester, expected: list[str], *args: str, failed: int = 1
) -> pytest.RunResult:
    """Run pytest in the lab with `args`: `failed` tests fail, printing `expected` in order."""
    result = pytester.runpytest(*args)
    result.assert_outcomes(failed=failed)
    result.stdout.fnmatch_lines(expected)
    return result


def reported_path(result: pytest.RunResult, label: str) -> Path:
    """The path a failure message gives after `label` (`heat-map`, `render`)."""
    match = re.search(rf"^E\s+{label}\s+(\S+)$", result.stdout.str(), re.MULTILINE)
    assert match, result.stdout.str()
    return Path(match.group(1))


def test_importing_fxcompat_never_imports_pytest() -> None:
    code = (
        "import sys, fxcompat, fxcompat.cli, fxcompat.compare, fxcompat.scene; "
        "print('pytest' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_loading_the_plugin_leaves_the_rest_of_fxcompat_for_later() -> None:
    # Every pytest run where fxcompat is installed loads the plugin.
    code = (
        "import sys, pytest, fxcompat.testing; "
        "print(sorted(m for m in ('numpy', 'fxcompat.scene', 'fxcompat.compare') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


# ---- reference images ---------------------------------------------------------------------


def test_a_missing_reference_fails_and_says_how_to_make_it(lab: pytest.Pytester) -> None:
    result = failing(
        lab,
        [
            "*no reference image references/lab1/gradient.png; the render is in *"
            "gradient.actual.png. Run pytest --update-references to create it*"
        ],
    )
    render = re.search(r"the render is in (\S+)\. Run", result.stdout.str())
    assert render and Path(render.group(1)).exists()
    assert not (lab.path / "references").exists()


def test_update_writes_the_reference_beside_the_test_and_a_rerun_passes(
    lab: pytest.Pytester,
) -> None:
    lab.runpytest("--update-references").assert_outcomes(passed=1)
    reference = lab.path / "references" / "lab1" / "gradient.png"
    np.testing.assert_array_equal(np.asarray(Image.open(reference)), gradient())
    lab.runpytest().assert_outcomes(passed=1)


def test_a_changed_image_fails_with_the_metrics_and_a_heat_map(lab: pytest.Pytester) -> None:
    lab.runpytest("--update-references").assert_outcomes(passed=1)
    np.save(lab.path / "render.npy", gradient(change=40))
    result = failing(
        lab,
        [
            "*the render differs from references/lab1/gradient.png: differ: 1 pixels (1.56%)*",
            "*max error*40/255*",
            "*mean error*",
            "*PSNR*dB",
            "*over tolerance*1 pixels*",
            "*--update-references if the change is intended*",
        ],
    )
    heatmap, render = reported_path(result, "heat-map"), reported_path(result, "render")
    assert heatmap.name == "gradient.diff.png" and heatmap.exists()
    np.testing.assert_array_equal(np.asarray(Image.open(render)), gradient(change=40))
    assert lab.path not in heatmap.parents  # the tmp_path, never the lab's folder
    reference = lab.path / "references" / "lab1" / "gradient.png"
    np.testing.assert_array_equal(np.asarray(Image.open(reference)), gradient())
    assert sorted(p.name for p in reference.parent.iterdir()) == ["gradient.png"]


def test_a_size_change_fails_naming_both_sizes(lab: pytest.Pytester) -> None:
    lab.runpytest("--update-references").assert_outcomes(passed=1)
    np.save(lab.path / "render.npy", gradient()[:4])
    failing(lab, ["*the render is 8x4 but references/lab1/gradient.png is 8x8; the render is in *"])


def test_a_tolerance_lets_a_small_change_pass(lab: pytest.Pytester) -> None:
    lab.runpytest("--update-references").assert_outcomes(passed=1)
    np.save(lab.path / "render.npy", gradient(change=3))
    lab.runpytest().assert_outcomes(failed=1)
    lab.makepyfile(test_lab=LAB_TEST.replace("image)", "image, tolerance=3 / 255)"))
    lab.runpytest().assert_outcomes(passed=1)


def test_a_bad_name_or_image_fails_with_the_message(pytester: pytest.Pytester) -> None:
    pytester.makepyfile(
        """
        import numpy as np

        def test_up(assert_matches_reference):
            assert_matches_reference("../outside", np.zeros((2, 2, 4), np.uint8))

        def test_shape(assert_matches_reference):
            assert_matches_reference("flat", np.zeros((2, 2), np.uint8))
        """
    )
    failing(
        pytester,
        [
            "*a reference name is a relative path*not '../outside'",
            "*the render: an array of shape (2, 2); expected (height, width, 4)*",
        ],
        failed=2,
    )


def test_the_ini_key_moves_the_references_relative_to_the_inifile(
    pytester: pytest.Pytester,
) -> None:
    pytester.makeini("[pytest]\nfxcompat_references = images/expected\n")
    lab1 = pytester.mkpydir("labs") / "lab1"
    lab1.mkdir()
    (lab1 / "test_lab.py").write_text(LAB_TEST, encoding="utf-8")
    np.save(lab1 / "render.npy", gradient())
    pytester.runpytest("--update-references").assert_outcomes(passed=1)
    assert (pytester.path / "images" / "expected" / "lab1" / "gradient.png").exists()
    assert not (lab1 / "references").exists()
    # the default: beside the test
    failing(
        pytester,
        ["*no reference image labs/lab1/references/lab1/gradient.png*"],
        "-o",
        "fxcompat_references=",
    )
    pytester.runpytest().assert_outcomes(passed=1)


def test_the_plugin_can_be_turned_off(lab: pytest.Pytester) -> None:
    result = lab.runpytest("-p", "no:fxcompat")
    result.assert_outcomes(errors=1)
    result.stdout.fnmatch_lines(["*fixture 'assert_matches_reference' not found*"])


def test_the_installed_entry_point_loads_it_in_a_fresh_pytest(lab: pytest.Pytester) -> None:
    result = lab.runpytest_subprocess("--update-references")
    result.assert_outcomes(passed=1)
    assert (lab.path / "references" / "lab1" / "gradient.png").exists()
    assert "--update-references" in lab.runpytest_subprocess("--help").stdout.str()


# ---- rendering ----------------------------------------------------------------------------


def test_fxcompat_render_draws_the_effect_beside_the_test(
    ctx: Any, pytester: pytest.Pytester
) -> None:
    read = "float4 PS(float2 uv : TEXCOORD1) : COLOR0 { return float4(uv, 0, 1); }"
    unwritten = lines(PASS_THROUGH_VS, read, one_pass_technique())
    pytester.makefile(".fx", flat=FLAT_FX, unwritten=unwritten)
    swatch = np.full((4, 4, 3), (10, 200, 30), dtype=np.uint8)
    Image.fromarray(swatch).save(pytester.path / "swatch.png")
    pytester.makepyfile(
        f"""
        import numpy as np
        import pytest

        from fxcompat.testing import FxcompatWarning

        def test_quad(fxcompat_render):
            image = fxcompat_render(
                "flat.fx", model="quad", parameters={{"Tint": (0, 1, 0, 1)}}, size=(32, 16)
            )
            assert image.shape == (16, 32, 4) and image.dtype == np.uint8
            assert image[8, 16].tolist() == image[0, 0].tolist() == [0, 255, 0, 255]

        def test_sphere(fxcompat_render):
            image = fxcompat_render("flat.fx", model="sphere", size=(64, 64))
            assert image[32, 32].tolist() == [255, 0, 0, 255]
            assert image[0, 0].tolist() == {CORNFLOWER_BLUE}

        def test_texture(fxcompat_render):
            image = fxcompat_render(
                "flat.fx", model="quad", technique="Textured", textures={{"Swatch": "swatch.png"}}
            )
            assert image.shape == (256, 256, 4)
            assert image[128, 128].tolist() == [10, 200, 30, 255]

        def test_warning(fxcompat_render):
            with pytest.warns(FxcompatWarning, match="warning X4502: pixel shader reads TEXCOORD1"):
                fxcompat_render("unwritten.fx", model="quad", size=(4, 4))
        """
    )
    pytester.runpytest().assert_outcomes(passed=4)


def test_fxcompat_render_gives_what_fxcompat_render_writes(
    ctx: Any, fxcompat_render: Any, tmp_path: Path
) -> None:
    effect = tmp_path / "flat.fx"
    effect.write_text(FLAT_FX, encoding="utf-8")
    out = tmp_path / "cli.png"
    command = ["render", str(effect), "--model", "sphere", "--set", "Tint=0.2,0.4,0.6,1"]
    assert main([*command, "--size", "96x64", "--output", str(out)]) == 0
    # One flat colour: the image is what the CLI writes, and the plugin says it looks empty
    with pytest.warns(FxcompatWarning, match="E0004: the colour output is constant"):
        image = fxcompat_render(
            effect, model="sphere", parameters={"Tint": [0.2, 0.4, 0.6, 1]}, size=(96, 64)
        )
    np.testing.assert_array_equal(image, np.asarray(Image.open(out).convert("RGBA")))


def test_a_mistake_fails_the_lab_test_with_the_located_message(pytester: pytest.Pytester) -> None:
    pytester.makefile(".fx", broken="float4 Tint = float4(1, 0, 0, 1)\nfloat4 Flat() : COLOR0;\n")
    pytester.makepyfile(
        """
        def test_broken(fxcompat_render):
            fxcompat_render("broken.fx", model="quad")

        def test_missing(fxcompat_render):
            fxcompat_render("missing.fx", model="sphere")

        def test_value(fxcompat_render):
            fxcompat_render("broken.fx", parameters={"Tint": "red"})
        """
    )
    result = failing(
        pytester,
        [
            "E * Failed: *broken.fx(2,1): error X3000: syntax error: unexpected 'float4'*",
            "E *float4 Flat() : COLOR0;",
            "E *^~~~~~",
            "E * Failed: error X1507: cannot open effect file *missing.fx*",
            "E * Failed: error E0300: parameters?'Tint'? must be a number*not 'red'",
        ],
        failed=3,
    )
    assert "fxcompat/" not in result.stdout.str()  # the message, not fxcompat's stack


def doc_block(language: str) -> str:
    """The one `language` block of docs/compare.md's section on the fixtures."""
    text = (ROOT / "docs" / "compare.md").read_text(encoding="utf-8")
    section = text.split("## Reference images in a lab's tests", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(rf"^```{language}[^\n]*\n(.*?)^```", section, re.MULTILINE | re.DOTALL)
    assert len(blocks) == 1, language
    return str(blocks[0])


def test_the_documented_lab_works_as_documented(ctx: Any, pytester: pytest.Pytester) -> None:
    effect = pytester.path / "lab.fx"
    effect.write_text(doc_block("hlsl"), encoding="utf-8")
    pytester.makepyfile(test_lab=doc_block("python"))
    bricks = np.indices((64, 64)).sum(axis=0) // 8 % 2 * 120 + 60
    Image.fromarray(np.stack([bricks, bricks // 2, bricks // 3], -1).astype(np.uint8)).save(
        pytester.path / "brick.png"
    )
    pytester.runpytest().assert_outcomes(passed=1, failed=1)
    pytester.runpytest("--update-references").assert_outcomes(passed=2)
    assert (pytester.path / "references" / "lab3" / "lit-sphere.png").exists()
    pytester.runpytest().assert_outcomes(passed=2)
    source = effect.read_text(encoding="utf-8").splitlines()
    assert source[36] == "    float3 n = normalize(normal);"  # the docs' "line 37"
    source[36] = source[36].rstrip(";")
    effect.write_text("\n".join(source), encoding="utf-8")
    failing(pytester, ["E * Failed: */lab.fx(38,5): error X3000: syntax error: *"], failed=2)
