"""The GL runtime: sampler states honoured, mip levels uploaded, parameters, driver errors."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import fxcompat
from fxcompat.content import MeshData, TextureData
from fxcompat.diagnostics import Code, FxError
from fxcompat.runtime import render_effect, xna

TEXTURED_FX = """\
float4x4 WorldViewProjection;
texture2D Tex;
sampler2D TexSampler = sampler_state
{
    Texture = <Tex>;
    MinFilter = %(min)s;
    MagFilter = %(mag)s;
    MipFilter = %(mip)s;
    AddressU = %(address)s;
    AddressV = %(address)s;
};
struct VSOut { float4 Position : POSITION0; float2 UV : TEXCOORD0; };
VSOut VS(float4 position : POSITION0, float2 uv : TEXCOORD0)
{
    VSOut o;
    o.Position = mul(position, WorldViewProjection);
    o.UV = uv * %(repeat)s;
    return o;
}
float4 PS(VSOut input) : COLOR0 { return tex2D(TexSampler, input.UV); }
technique Textured
{
    pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }
}
"""


def textured_effect(ctx: Any, tmp_path: Path, **states: str) -> fxcompat.Effect:
    settings = {"min": "linear", "mag": "linear", "mip": "linear", "address": "wrap", "repeat": "1"}
    settings.update(states)
    path = tmp_path / "textured.fx"
    path.write_text(TEXTURED_FX % settings)
    effect = fxcompat.load_effect(path, ctx=ctx)
    effect.parameters["WorldViewProjection"].set_value(np.eye(4))
    return effect


def screen_quad() -> MeshData:
    """Clip-space quad covering the target, clockwise front, UV (0,0) at the top-left."""
    positions = [(-1, -1, 0.5), (1, -1, 0.5), (1, 1, 0.5), (-1, 1, 0.5)]
    uvs = [(0, 1), (1, 1), (1, 0), (0, 0)]
    return MeshData(positions, [(3, 2, 1), (3, 1, 0)], uvs=uvs, name="quad")


def checker(size: int) -> np.ndarray:
    cells = (np.add.outer(np.arange(size), np.arange(size)) % 2).astype(np.uint8) * 255
    return np.dstack([cells, cells, cells, np.full_like(cells, 255)])


def test_image_row_zero_is_the_top_row_and_uv_origin_top_left(ctx: Any, tmp_path: Path) -> None:
    texels = np.zeros((2, 2, 4), np.uint8)
    texels[0, 0] = (255, 0, 0, 255)  # top-left red
    texels[1, 1] = (0, 0, 255, 255)  # bottom-right blue
    effect = textured_effect(ctx, tmp_path, min="point", mag="point", mip="none")
    effect.parameters["Tex"].set_value(TextureData((texels,)))
    image = render_effect(effect, screen_quad(), (8, 8))
    assert tuple(image[0, 0]) == (255, 0, 0, 255)
    assert tuple(image[7, 7]) == (0, 0, 255, 255)


def test_mag_filter_point_keeps_texels_linear_blends_them(ctx: Any, tmp_path: Path) -> None:
    quad = screen_quad()
    results = {}
    for mag in ("point", "linear"):
        effect = textured_effect(ctx, tmp_path, mag=mag, mip="none")
        effect.parameters["Tex"].set_value(TextureData((checker(4),)))
        results[mag] = render_effect(effect, quad, (64, 64))[..., 0]
    assert set(np.unique(results["point"])) == {0, 255}
    assert 0 < np.mean((results["linear"] > 10) & (results["linear"] < 245))


def test_mip_filter_samples_the_uploaded_levels(ctx: Any, tmp_path: Path) -> None:
    # Each level a different colour: minified 16x, the quad must show level 4 (blue).
    colours = [(255, 0, 0), (0, 255, 0), (255, 255, 0), (255, 0, 255), (0, 0, 255), (0, 255, 255)]
    levels = tuple(
        np.full((32 >> i, 32 >> i, 4), (*c, 255), np.uint8) for i, c in enumerate(colours)
    )
    effect = textured_effect(ctx, tmp_path, mip="point", repeat="16")
    effect.parameters["Tex"].set_value(TextureData(levels))
    image = render_effect(effect, screen_quad(), (32, 32))
    assert tuple(image[16, 16, :3]) == (0, 0, 255)
    no_mips = textured_effect(ctx, tmp_path, mip="none", repeat="16")
    no_mips.parameters["Tex"].set_value(TextureData(levels))
    assert tuple(render_effect(no_mips, screen_quad(), (32, 32))[16, 16, :3]) == (255, 0, 0)


def test_address_clamp_stretches_the_edge_texel(ctx: Any, tmp_path: Path) -> None:
    texels = np.zeros((2, 2, 4), np.uint8)
    texels[:, 1] = (255, 255, 255, 255)  # right column white
    images = {}
    for address in ("wrap", "clamp"):
        effect = textured_effect(
            ctx, tmp_path, address=address, repeat="2", mag="point", mip="none"
        )
        effect.parameters["Tex"].set_value(TextureData((texels,)))
        images[address] = render_effect(effect, screen_quad(), (16, 16))[..., 0]
    assert images["wrap"][8, 9] == 0  # u just past 1: wraps back to the black column
    assert images["clamp"][8, 9] == 255  # clamped to the white edge


def test_driver_errors_map_back_to_the_effect_line(ctx: Any) -> None:
    effect = fxcompat.load_effect(
        Path(__file__).parent.parent / "effects" / "NormalMap.fx", ctx=ctx
    )
    error = effect.driver_error("0:63(12): error: something the driver disliked")
    (diagnostic,) = error.diagnostics
    assert diagnostic.code is Code.DRIVER
    assert diagnostic.span is not None and diagnostic.span.line == 63
    assert diagnostic.span.file.endswith("NormalMap.fx")


def test_xna_matrices_follow_xna_conventions() -> None:
    view = xna.create_look_at((0, 0, 3), (0, 0, 0), (0, 1, 0))
    np.testing.assert_allclose(xna.transform([[0, 0, 0]], view), [[0, 0, -3, 1]])
    projection = xna.create_perspective_field_of_view(np.pi / 2, 1.0, 1.0, 10.0)
    near, far = xna.transform([[0, 0, -1], [0, 0, -10]], projection)
    np.testing.assert_allclose([near[2] / near[3], far[2] / far[3]], [0.0, 1.0], atol=1e-12)


def test_a_driver_compile_error_is_located_in_the_effect(ctx: Any) -> None:
    # Our GLSL should always compile; to see the driver's own log mapped back, one statement
    # of the translated pixel shader is broken after translation, under its `#line`.
    path = Path(__file__).parent.parent / "effects" / "NormalMap.fx"
    effect = fxcompat.load_effect(path, ctx=ctx)
    effect_pass = effect.current_technique.passes[0]
    glsl = effect_pass.glsl
    lines = glsl.fragment.splitlines()
    at = next(i for i, line in enumerate(lines) if "normalize(" in line and "=" in line)
    fx_line = int(lines[at - 1].split()[1])
    lines[at] = lines[at].replace("normalize(", "no_such_function(", 1)
    effect_pass.glsl = dataclasses.replace(glsl, fragment="\n".join(lines) + "\n")
    with pytest.raises(fxcompat.FxError) as raised:
        effect_pass.apply()
    (diagnostic,) = raised.value.diagnostics
    assert diagnostic.code is Code.DRIVER and "no_such_function" in diagnostic.message
    assert diagnostic.span is not None and diagnostic.span.file.endswith("NormalMap.fx")
    assert diagnostic.span.line == fx_line
    statement = diagnostic.span.source.line(fx_line)
    assert diagnostic.span.col == len(statement) - len(statement.lstrip()) + 1
    assert str(diagnostic.span).endswith(f"NormalMap.fx({fx_line},{diagnostic.span.col})")


def test_a_driver_link_error_points_at_the_pass(ctx: Any) -> None:
    path = Path(__file__).parent.parent / "effects" / "NormalMap.fx"
    effect = fxcompat.load_effect(path, ctx=ctx)
    effect_pass = effect.current_technique.passes[0]
    glsl = effect_pass.glsl
    # A varying whose type differs between the stages fails to link (no line in the log).
    fragment = glsl.fragment.replace("in vec3 v_TEXCOORD1;", "in vec4 v_TEXCOORD1;", 1)
    fragment = fragment.replace("v_TEXCOORD1", "v_TEXCOORD1.xyz").replace(
        "in vec4 v_TEXCOORD1.xyz;", "in vec4 v_TEXCOORD1;"
    )
    effect_pass.glsl = dataclasses.replace(glsl, fragment=fragment)
    with pytest.raises(fxcompat.FxError) as raised:
        effect_pass.apply()
    (diagnostic,) = raised.value.diagnostics
    assert diagnostic.code is Code.DRIVER
    assert diagnostic.span == effect_pass.model.span


def test_nvidia_style_driver_logs_are_located_too(ctx: Any) -> None:
    path = Path(__file__).parent.parent / "effects" / "NormalMap.fx"
    effect = fxcompat.load_effect(path, ctx=ctx)
    error = effect.driver_error('0(63) : error C1008: undefined variable "x"')
    (diagnostic,) = error.diagnostics
    assert diagnostic.span is not None and diagnostic.span.line == 63
    assert "C1008" in diagnostic.message


CUBE_FX = """\
TEXTURE_TYPE Sky;
samplerCUBE SkySampler = sampler_state { Texture = <Sky>; };
float4 VS(float4 p : POSITION0, inout float3 d : TEXCOORD0) : POSITION0 { return p; }
float4 PS(float3 d : TEXCOORD0) : COLOR0 { return texCUBE(SkySampler, d); }
technique Sky { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""


def test_a_texture_of_the_wrong_dimension_names_the_parameter(ctx: Any, tmp_path: Path) -> None:
    typed = tmp_path / "typed.fx"
    typed.write_text(CUBE_FX.replace("TEXTURE_TYPE", "textureCUBE"))
    effect = fxcompat.load_effect(typed, ctx=ctx)
    flat = TextureData((checker(2),), name="checker.png")
    with pytest.raises(
        fxcompat.FxError, match=r"'Sky' is read as a cube texture, but 'checker\.png' is a 2D"
    ):
        effect.parameters["Sky"].set_value(flat)
    # An untyped `texture` is checked when the pass binds it to its samplerCUBE.
    untyped = tmp_path / "untyped.fx"
    untyped.write_text(CUBE_FX.replace("TEXTURE_TYPE", "texture"))
    effect = fxcompat.load_effect(untyped, ctx=ctx)
    effect.parameters["Sky"].set_value(flat)
    with pytest.raises(fxcompat.FxError, match="'Sky' is read as a cube texture") as raised:
        effect.current_technique.passes[0].apply()
    assert raised.value.diagnostics[0].code is Code.PARAMETER


def test_set_value_copies_the_array(ctx: Any, tmp_path: Path) -> None:
    effect = textured_effect(ctx, tmp_path)
    world = np.eye(4)
    effect.parameters["WorldViewProjection"].set_value(world)
    world[0, 0] = 5.0  # the caller's array changes afterwards; the parameter must not
    assert effect.parameters["WorldViewProjection"].value[0, 0] == 1.0


SHARED_VALUES_FX = """\
float4 Tint;
float Scale = 1;
float4 VS(float4 p : POSITION0) : POSITION0 { return p; }
float4 FullPS() : COLOR0 { return Tint * Scale; }
float4 HalfPS() : COLOR0 { return Tint * 0.5; }
technique Full
{ pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 FullPS(); } }
technique Half
{ pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 HalfPS(); } }
"""


def test_each_draw_sees_every_value_set_before_it(ctx: Any, tmp_path: Path) -> None:
    # A GL program keeps its uniforms, so apply() writes only what was set since that program
    # last drew: each program must still see every value set since, whichever drew between.
    path = tmp_path / "shared.fx"
    path.write_text(SHARED_VALUES_FX)
    effect = fxcompat.load_effect(path, ctx=ctx)
    tint, scale = effect.parameters["Tint"], effect.parameters["Scale"]

    def draw(technique: str) -> tuple[int, ...]:
        effect.current_technique = effect.techniques[technique]
        return tuple(int(v) for v in render_effect(effect, screen_quad(), (2, 2))[0, 0, :3])

    tint.set_value((0.8, 0.0, 0.0, 1.0))
    assert (draw("Full"), draw("Half")) == ((204, 0, 0), (102, 0, 0))
    tint.set_value((0.0, 0.8, 0.0, 1.0))  # Half drew the red last: it must see the green
    assert (draw("Half"), draw("Full")) == ((0, 102, 0), (0, 204, 0))
    scale.set_value(0.25)  # only Scale is new: Tint stays as set
    assert (draw("Full"), draw("Full"), draw("Half")) == ((0, 51, 0), (0, 51, 0), (0, 102, 0))
    # A uniform written into the program by other code stands until its parameter is set.
    full = effect.techniques["Full"].passes[0]
    full.program["Tint"].write(np.array([0.0, 0.0, 0.8, 1.0], "f4").tobytes())
    assert draw("Full") == (0, 0, 51)
    tint.set_value((0.8, 0.8, 0.0, 1.0))
    assert draw("Full") == (51, 51, 0)


TWO_TECHNIQUES_FX = """\
texture Flat;
texture Sky;
sampler FlatSampler = sampler_state { Texture = <Flat>; };
samplerCUBE SkySampler = sampler_state { Texture = <Sky>; };
float4 VS(float4 p : POSITION0, inout float2 uv : TEXCOORD0) : POSITION0 { return p; }
float4 FlatPS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(FlatSampler, uv); }
float4 SkyPS(float2 uv : TEXCOORD0) : COLOR0 { return texCUBE(SkySampler, float3(uv, 1)); }
technique UsesFlat
{ pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 FlatPS(); } }
technique UsesSky
{ pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 SkyPS(); } }
"""


def test_only_what_the_technique_reads_is_uploaded(ctx: Any, tmp_path: Path) -> None:
    # `Sky` holds a 2D image, which its samplerCUBE cannot read: drawing the technique that
    # reads only `Flat` never touches it (and the quad has no normals, which nothing reads).
    path = tmp_path / "two.fx"
    path.write_text(TWO_TECHNIQUES_FX)
    effect = fxcompat.load_effect(path, ctx=ctx)
    effect.parameters["Flat"].set_value(TextureData((checker(2),)))
    effect.parameters["Sky"].set_value(TextureData((checker(2),), name="flat.png"))
    image = render_effect(effect, screen_quad(), (4, 4))
    assert image[..., 0].max() > 0  # the checker was uploaded and read
    effect.current_technique = effect.techniques["UsesSky"]
    with pytest.raises(fxcompat.FxError, match="'Sky' is read as a cube texture"):
        render_effect(effect, screen_quad(), (4, 4))


def test_render_effect_draws_as_the_cli_does_unless_told_otherwise(ctx: Any) -> None:
    """Over CornflowerBlue and opaque by default; `clear=` and `keep_alpha=` as --clear and
    --keep-alpha. The triangle covers the top-left half and writes alpha 0.5."""
    from fxcompat.compiler import compile_effect
    from fxcompat.runtime import TRANSPARENT, Effect
    from fxcompat.source import SourceFile
    from tests.effects import PASS_THROUGH_VS, lines, one_pass_technique

    source = lines(PASS_THROUGH_VS, "float4 PS() : COLOR0 { return 0.5; }", one_pass_technique())
    effect = Effect(compile_effect(SourceFile("half.fx", source)), ctx)
    triangle = MeshData([(-1, 1, 0.5), (1, 1, 0.5), (-1, -1, 0.5)], [(0, 1, 2)])
    default = render_effect(effect, triangle, (8, 8))
    assert tuple(default[7, 7]) == (100, 149, 237, 255)  # the background, CornflowerBlue
    assert tuple(default[0, 0]) == (128, 128, 128, 255)  # the shader's colour, made opaque
    kept = render_effect(effect, triangle, (8, 8), TRANSPARENT, keep_alpha=True)
    assert tuple(kept[7, 7]) == (0, 0, 0, 0) and kept[0, 0, 3] == 128
    red = render_effect(effect, triangle, (8, 8), clear=(1.0, 0.0, 0.0, 1.0))
    assert tuple(red[7, 7]) == (255, 0, 0, 255)


REGISTER_SAMPLER_FX = """
sampler Scene : register(s0);
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(Scene, uv) * 0.5; }
technique Post { pass P0 { PixelShader = compile ps_2_0 PS(); } }
"""


def test_a_sampler_naming_no_texture_reads_the_texture_set_on_it(ctx: Any) -> None:
    """SpriteBatch binds its texture to register s0, MonoGame makes such a sampler a texture
    parameter of its own name: the texture is set on the sampler, on GL and in the reference
    renderer alike, and the translation says so."""
    from fxcompat.compiler import compile_effect
    from fxcompat.reference import render_reference_rgba8
    from fxcompat.runtime import TRANSPARENT, Effect
    from fxcompat.source import SourceFile

    compiled = compile_effect(SourceFile("post.fx", REGISTER_SAMPLER_FX))
    note = "sampler 'Scene' reads the texture set on the sampler itself"
    assert any(note in line for line in compiled.translation.adaptations)
    effect = Effect(compiled, ctx)
    texels = np.zeros((2, 2, 4), np.uint8)
    texels[..., 0], texels[..., 3] = 200, 255
    effect.parameters["Scene"].set_value(TextureData((texels,)))
    quad = screen_quad()
    image = render_effect(effect, quad, (4, 4), TRANSPARENT, keep_alpha=True)
    assert tuple(image[1, 1]) == (100, 0, 0, 128)
    reference = render_reference_rgba8(effect, quad, (4, 4))
    assert np.abs(reference.astype(int) - image.astype(int)).max() <= 1


def test_a_sampler_that_names_its_texture_is_not_given_one(ctx: Any, tmp_path: Path) -> None:
    effect = textured_effect(ctx, tmp_path, min="point", mag="point", mip="none")
    sampler = next(p for p in effect.parameters if p.name.endswith("Sampler"))
    with pytest.raises(FxError, match="is a sampler of texture 'Tex'; set the texture instead"):
        sampler.set_value(TextureData((np.zeros((1, 1, 4), np.uint8),)))


FALLBACK_FX = """
float4 PS() : COLOR0 { return float4(0, 1, 0, 1); }
technique Shaded { pass P0 { PixelShader = compile ps_2_0 PS(); } }
technique FixedFunction { pass Old {} }
"""


def test_a_fixed_function_pass_loads_and_refuses_to_draw(ctx: Any) -> None:
    from fxcompat.compiler import compile_effect
    from fxcompat.runtime import Effect
    from fxcompat.source import SourceFile

    compiled = compile_effect(SourceFile("fallback.fx", FALLBACK_FX))
    (warning,) = [w for w in compiled.warnings if "fixed-function pipeline" in w.message]
    assert warning.code is Code.UNSUPPORTED and warning.span is not None
    effect = Effect(compiled, ctx)
    assert tuple(render_effect(effect, screen_quad(), (2, 2))[0, 0]) == (0, 255, 0, 255)
    effect.current_technique = effect.techniques["FixedFunction"]
    with pytest.raises(FxError, match="'Old' has no shaders: D3D9 draws it with the fixed"):
        render_effect(effect, screen_quad(), (2, 2))


def test_a_mesh_with_nothing_to_draw_is_a_content_error(ctx: Any, tmp_path: Path) -> None:
    effect = textured_effect(ctx, tmp_path)
    empty = MeshData([(0, 0, 0), (1, 0, 0), (0, 1, 0)], np.zeros((0, 3), int), name="empty")
    from fxcompat.reference import render_reference

    for draw in (render_effect, render_reference):  # GL and the reference refuse it alike
        with pytest.raises(FxError, match="mesh 'empty' has no triangles to draw") as info:
            draw(effect, empty, (4, 4))
        assert info.value.diagnostics[0].code is Code.CONTENT
