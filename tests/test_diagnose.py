"""Nothing drawn, diagnosed: an empty or one-colour render gets its likely cause in words.

Each case is a small effect of ours that draws nothing (or one flat colour) for exactly one
reason; it is drawn on the GL path, and `explain_empty` must name the cause and the parameter
or state to change. A normal render gets no diagnosis.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from fxcompat.cli import main
from fxcompat.compiler import compile_effect
from fxcompat.content import MeshData, make_texture, uv_sphere
from fxcompat.content.primitives import y_up
from fxcompat.diagnose import explain_empty, image_score, meaningful
from fxcompat.diagnostics import Code, Severity
from fxcompat.runtime import xna
from fxcompat.runtime.effect import Effect
from fxcompat.source import SourceFile
from tests.test_reference import gl_render

SIZE = (64, 64)
CLEAR = (0.0, 0.0, 0.0, 0.0)
CORNFLOWER = (100 / 255, 149 / 255, 237 / 255, 1.0)  # render's default clear colour

LIT_FX = """\
float4x4 WorldViewProjection;
float3 LightDirection = float3(-0.5, -0.6, -0.6);
float3 LightColor = float3(1.0, 0.9, 0.7);
texture Diffuse;
sampler DiffuseSampler = sampler_state {{ Texture = <Diffuse>; }};
struct VSOut {{ float4 Position : POSITION0; float3 Normal : TEXCOORD0; float2 UV : TEXCOORD1; }};
VSOut LitVS(float4 position : POSITION0, float3 normal : NORMAL0, float2 uv : TEXCOORD0)
{{
    VSOut o;
    o.Position = mul(position, WorldViewProjection);
    o.Normal = normal;
    o.UV = uv;
    return o;
}}
float4 LitPS(VSOut i) : COLOR0
{{
    float light = saturate(dot(normalize(i.Normal), -normalize(LightDirection)));
    return {colour};
}}
technique Lit {{ pass P0 {{ {states}
    VertexShader = compile vs_2_0 LitVS(); PixelShader = compile ps_2_0 LitPS(); }} }}
"""
SHADED = "float4(LightColor * (0.15 + 0.85 * light), 1)"
UV_COLOUR = "float4(i.UV, 0.5 + 0.5 * light, 1)"
TEXTURED = "tex2D(DiffuseSampler, i.UV) * (0.5 + 0.5 * light)"

SPHERE = y_up(uv_sphere(32, 16))
VIEW = xna.create_look_at((0, 0, 3), (0, 0, 0), (0, 1, 0))
PROJECTION = xna.create_perspective_field_of_view(np.pi / 4, 1.0, 0.1, 100.0)


def lit(
    ctx: Any, *, colour: str = SHADED, states: str = "", wvp: Any = VIEW @ PROJECTION
) -> Effect:
    source = SourceFile("lit.fx", LIT_FX.format(colour=colour, states=states))
    effect = Effect(compile_effect(source), ctx)
    if wvp is not None:
        effect.parameters["WorldViewProjection"].set_value(wvp)
    return effect


def diagnose(ctx: Any, effect: Effect, mesh: MeshData = SPHERE) -> list[str]:
    """The messages for the effect's GL render of `mesh`; each an E0004 warning."""
    image = gl_render(ctx, effect, mesh, SIZE)
    found = explain_empty(effect, [mesh], image, CLEAR)
    assert all(d.code is Code.NOTHING_DRAWN and d.severity is Severity.WARNING for d in found)
    return [d.message for d in found]


def test_meaningful_means_covered_with_colours() -> None:
    image = np.zeros((10, 10, 4), np.uint8)
    assert not meaningful(image, CLEAR)
    image[0, :8, 0] = np.arange(1, 9) * 20  # 8 pixels of 8 reds: under 1 % of 100? no, 8 %
    assert image_score(image, CLEAR) == (0.08, 8)
    assert meaningful(image, CLEAR)
    image[0, 7, 0] = image[0, 6, 0]  # 7 colours: flat enough
    assert not meaningful(image, CLEAR)
    wide = np.zeros((100, 200, 4), np.float32)
    wide[0, :100, 1] = np.linspace(0.1, 1, 100)  # 0.5 % of the pixels
    assert not meaningful(wide, CLEAR)


def test_a_normal_render_gets_no_diagnosis(ctx: Any) -> None:
    assert diagnose(ctx, lit(ctx)) == []


def test_a_zero_position_transform_is_named(ctx: Any) -> None:
    (message,) = diagnose(ctx, lit(ctx, wvp=None))
    assert message.startswith("the position transform is zero: 'WorldViewProjection'")
    assert "POSITION depends on it" in message


@pytest.mark.parametrize(
    ("view", "projection", "expected"),
    [
        (xna.create_look_at((0, 0, 3), (0, 0, 6), (0, 1, 0)), PROJECTION, "behind the camera"),
        (VIEW, xna.create_perspective_field_of_view(np.pi / 4, 1.0, 0.1, 1.5),
         "beyond the far plane (depth z/w > 1)"),
        (xna.create_look_at((6, 0, 3), (6, 0, 0), (0, 1, 0)), PROJECTION, "left of the view"),
    ],
)  # fmt: skip
def test_every_vertex_clipped_says_which_way(
    ctx: Any, view: Any, projection: Any, expected: str
) -> None:
    (message,) = diagnose(ctx, lit(ctx, wvp=view @ projection))
    assert message.startswith(f"every vertex is clipped: all {len(SPHERE.faces)} triangles")
    assert expected in message


def test_culling_every_triangle_names_the_cull_mode(ctx: Any) -> None:
    quad = MeshData(
        [(-1, 1, 0), (1, 1, 0), (1, -1, 0), (-1, -1, 0)],
        [(0, 2, 1), (0, 3, 2)],  # counter-clockwise as the camera sees them
        normals=[(0, 0, 1)] * 4,
        uvs=[(0, 0), (1, 0), (1, 1), (0, 1)],
        name="quad",
    )
    (message,) = diagnose(ctx, lit(ctx, colour=UV_COLOUR), quad)
    assert message.startswith(
        "CullMode = CCW (D3D's default: the pass does not set it) culled every triangle in "
        "pass 'P0'; the mesh winds the other way: set CullMode = CW (or None)"
    )


def test_colour_writes_off_is_named(ctx: Any) -> None:
    (message,) = diagnose(ctx, lit(ctx, states="ColorWriteEnable = 0;"))
    assert message.startswith("ColorWriteEnable = 0 in pass 'P0': it writes no colour channel")


def test_a_depth_test_that_rejects_everything_is_named(ctx: Any) -> None:
    (message,) = diagnose(ctx, lit(ctx, states="ZEnable = true; ZFunc = Greater;"))
    assert message.startswith(
        "the depth test rejects every pixel in pass 'P0' (ZFunc = Greater; the depth buffer "
        "clears to 1"
    )


def test_a_stencil_test_that_rejects_everything_is_named(ctx: Any) -> None:
    states = "StencilEnable = true; StencilFunc = Equal; StencilRef = 1;"
    (message,) = diagnose(ctx, lit(ctx, states=states))
    assert message.startswith(
        "the stencil test rejects every pixel in pass 'P0' (StencilFunc = Equal, StencilRef = 1"
    )


def test_alpha_zero_with_blending_is_fully_transparent(ctx: Any) -> None:
    states = "AlphaBlendEnable = true; SrcBlend = SrcAlpha; DestBlend = InvSrcAlpha;"
    effect = lit(ctx, colour="float4(i.UV, light, 0)", states=states)
    (message,) = diagnose(ctx, effect)
    assert message.startswith(
        "fully transparent: the pixel shader writes alpha 0 at every pixel and pass 'P0' "
        "blends (AlphaBlendEnable = true, SrcBlend = SrcAlpha)"
    )


@pytest.mark.parametrize("texture", [None, "black"])
def test_every_texture_unset_or_black_is_named(ctx: Any, texture: str | None) -> None:
    effect = lit(ctx, colour=TEXTURED)
    if texture == "black":
        black = np.zeros((8, 8, 4), np.uint8)
        black[..., 3] = 255
        effect.parameters["Diffuse"].set_value(make_texture(black, name="black.png"))
    (message,) = diagnose(ctx, effect)
    state = "unset" if texture is None else "all black"
    assert message.startswith(
        f"every texture the pass samples is unset or black, so each reads black: "
        f"'Diffuse' ({state})"
    )


def test_a_zero_light_direction_leaves_it_unlit(ctx: Any) -> None:
    effect = lit(ctx)
    effect.parameters["LightDirection"].set_value((0.0, 0.0, 0.0))
    (message,) = diagnose(ctx, effect)
    assert message == (
        "unlit: the light parameter 'LightDirection' is zero, so every pixel gets one colour; "
        "set it (a direction)"
    )


def test_a_constant_colour_output_is_named(ctx: Any) -> None:
    (message,) = diagnose(ctx, lit(ctx, colour="float4(0.8, 0.2, 0.2, 1)"))
    assert message.startswith(
        "the colour output is constant: every pixel drawn is (0.8, 0.2, 0.2, 1); the pixel "
        "shader's colour depends on nothing"
    )


def test_the_causes_are_located_where_to_change_them(ctx: Any) -> None:
    effect = lit(ctx, states="ColorWriteEnable = 0;")
    found = explain_empty(effect, [SPHERE], gl_render(ctx, effect, SPHERE, SIZE), CLEAR)
    span = found[0].span
    assert span is not None and (span.file, span.line) == ("lit.fx", 20)
    zero = lit(ctx, wvp=None)
    found = explain_empty(zero, [SPHERE], gl_render(ctx, zero, SPHERE, SIZE), CLEAR)
    span = found[0].span
    assert span is not None and (span.file, span.line) == ("lit.fx", 1)


def test_a_render_the_reference_draws_says_the_renderers_disagree(ctx: Any) -> None:
    effect = lit(ctx)
    (found,) = explain_empty(effect, [SPHERE], np.zeros((*SIZE, 4), np.uint8), CLEAR)
    assert found.message == (
        "the image covers 0.0% of the pixels with 0 colours, but the reference renderer draws "
        "the same scene: the two renderers disagree here (please report it)"
    )


def test_a_render_with_no_single_cause_says_so(ctx: Any) -> None:
    tiny = xna.create_scale(0.04) @ VIEW @ PROJECTION  # a sphere of a few pixels
    (message,) = diagnose(ctx, lit(ctx, wvp=tiny))
    assert message.startswith("nothing meaningful was drawn (")
    assert "no single cause was found" in message


# ---- where a user meets it: render, strict or not ----------------------------------------------

UNLIT_FX = LIT_FX.format(colour=SHADED, states="").replace(
    "float3 LightDirection = float3(-0.5, -0.6, -0.6);", "float3 LightDirection;"
)


def test_render_says_why_nothing_shows(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """`render --strict` of an effect whose light nobody sets: the image is written (it is
    what XNA draws) and the cause is a located warning; `-W error:E0004` makes it a failure
    that writes nothing."""
    effect = tmp_path / "unlit.fx"
    effect.write_text(UNLIT_FX, encoding="utf-8")
    out = tmp_path / "unlit.png"
    argv = ["render", str(effect), "--model", "sphere", "--size", "48x48", "--strict"]
    assert main([*argv, "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "warning E0004" in err and "LightDirection" in err, err
    assert out.exists()
    failed = tmp_path / "failed.png"
    assert main([*argv, "-o", str(failed), "-W", "error:E0004"]) == 1
    assert "E0004" in capsys.readouterr().err
    assert not failed.exists()


def test_the_rig_leaves_nothing_to_diagnose(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The same effect without --strict: the rig sets the transform and the light by name,
    so the render shows the sphere and no E0004 is said."""
    effect = tmp_path / "unlit.fx"
    effect.write_text(UNLIT_FX, encoding="utf-8")
    out = tmp_path / "lit.png"
    assert main(["render", str(effect), "--size", "48x48", "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "E0004" not in err
    assert "LightDirection ← " in err
    with Image.open(out) as image:
        assert meaningful(np.asarray(image.convert("RGBA")), CORNFLOWER)
