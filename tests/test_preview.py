"""The preview rig: what a dropped-in effect gets for what it leaves unset, and what it is told.

Names are tables (what real effects call their matrices, lights and maps, and the near misses
that must stay unset); the code analyses (mul orientation, a light direction's sense, whether
a vertex shader draws in clip space), the placeholders, texture shaders, SAS ranges and
resources each have their cases; and by pixels: an effect with unconventional names draws what
the same effect with XNA's names and every value given draws, on GL and the reference renderer.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from fxcompat.cli import main
from fxcompat.compiler import compile_effect
from fxcompat.content import encode_normal_map, height_to_normal_map, load_image, texels
from fxcompat.naming import role_of, texture_role_of, transform_of, words
from fxcompat.preview import BY, KEY_LIGHT_POSITION, KEY_TOWARD, choose_model, pose
from fxcompat.preview_code import light_senses, matrix_orientations
from fxcompat.preview_textures import bump_heights, placeholder, resource_file
from fxcompat.reference.noise import noise
from fxcompat.scene import (
    bind_effect,
    compile_scene,
    draw_scene,
    load_content,
    render_scene,
    transform_values,
)
from fxcompat.scene_file import Model, Value, compose_world, load_scene, one_model_scene
from fxcompat.source import SourceFile
from fxcompat.testing import FxcompatWarning
from tests.conftest import ROOT
from tests.effects import lines

TECHNIQUE = (
    "technique T { pass P { VertexShader = compile vs_2_0 VS(); "
    "PixelShader = compile ps_2_0 PS(); } }"
)

# ---- names ------------------------------------------------------------------------------------

WORDS = [
    ("g_mWorldViewProjection", ("g", "m", "world", "view", "projection")),
    ("matWVP", ("mat", "wvp")),
    ("WorldITXf", ("world", "it", "xf")),
    ("ViewIXf", ("view", "i", "xf")),
    ("view_proj_matrix", ("view", "proj", "matrix")),
    ("worldviewproj", ("world", "view", "proj")),
    ("WORLDINVERSETRANSPOSE", ("world", "inverse", "transpose")),
    ("fvEyePosition", ("fv", "eye", "position")),
    ("Lamp0Pos", ("lamp", "0", "pos")),
    ("ViewportSize", ("viewport", "size")),
    ("Bumpiness", ("bumpiness",)),
]


@pytest.mark.parametrize(("name", "expected"), WORDS)
def test_a_name_splits_into_its_words(name: str, expected: tuple[str, ...]) -> None:
    assert words(name) == expected


TRANSFORMS = [
    # XNA, MonoGame, course labs
    ("World", "the model's World"),
    ("WorldViewProjection", "World·View·Projection"),
    ("xWorld", "the model's World"),
    ("xViewProjection", "View·Projection"),
    ("matWorldViewProj", "World·View·Projection"),
    ("WorldViewProj", "World·View·Projection"),
    ("gWVP", "World·View·Projection"),
    ("WVP", "World·View·Projection"),
    # DirectX SDK
    ("g_mWorld", "the model's World"),
    ("g_mWorldViewProjection", "World·View·Projection"),
    ("g_mViewProj", "View·Projection"),
    ("g_mInvViewProj", "inverse of View·Projection"),
    ("mWorldViewProjection", "World·View·Projection"),
    # FX Composer / SAS
    ("WvpXf", "World·View·Projection"),
    ("WorldITXf", "inverse transpose of World"),
    ("ViewIXf", "inverse of View"),
    ("WORLDVIEWPROJECTION", "World·View·Projection"),
    ("VIEWINVERSE", "inverse of View"),
    ("WORLDINVERSETRANSPOSE", "inverse transpose of World"),
    ("WORLDIT", "inverse transpose of World"),
    ("VIEWI", "inverse of View"),
    ("WorldViewIT", "inverse transpose of World·View"),
    # RenderMonkey, OGRE, GL-minded effects
    ("matViewProjection", "View·Projection"),
    ("view_proj_matrix", "View·Projection"),
    ("worldviewproj", "World·View·Projection"),
    ("uModelView", "World·View"),
    ("uModelViewProjectionMatrix", "World·View·Projection"),
    ("MVP", "World·View·Projection"),
    ("ProjectionView", "View·Projection"),
    ("NormalMatrix", "inverse transpose of World"),
    ("WorldInverseTranspose", "inverse transpose of World"),
    ("WorldInvTrans", "inverse transpose of World"),
    ("ViewProjectionInverse", "inverse of View·Projection"),
    ("WorldTranspose", "transpose of World"),
]


@pytest.mark.parametrize(("name", "meaning"), TRANSFORMS)
def test_real_world_matrix_names_mean_their_transform(name: str, meaning: str) -> None:
    found = transform_of(name)
    assert found is not None and found.describe() == meaning


NOT_TRANSFORMS = [
    "WorldLightPos",  # the light's position in world space
    "ViewportSize",
    "ProjectionScale",
    "LightViewProjection",  # a shadow map's light, not the camera
    "ShadowMatrix",
    "MatrixTransform",  # SpriteBatch's projection: no camera transform
    "TextureMatrix",
    "Bones",
    "instanceTransform",
    "WorldProjection",  # skips View: no product an application sets
    "WorldWorld",
    "Inverse",
    "WorldTrans",  # a translation, perhaps
    "Overview",
]


@pytest.mark.parametrize("name", NOT_TRANSFORMS)
def test_near_misses_name_no_transform(name: str) -> None:
    assert transform_of(name) is None


ROLES = [
    ("LightDir", "light_direction"),
    ("vLightDirection", "light_direction"),
    ("g_LightDir", "light_direction"),
    ("LampDir", "light_direction"),
    ("xLightDirection", "light_direction"),
    ("DirToLight", "light_direction"),
    ("SunDirection", "light_direction"),
    ("lightPos", "light_position"),
    ("Lamp0Pos", "light_position"),
    ("PointLightPosition", "light_position"),
    ("WorldLightPos", "light_position"),
    ("LightPositions", "light_position"),
    ("LightColor", "light_color"),
    ("LightDiffuse", "light_color"),
    ("g_LightColor", "light_color"),
    ("DiffuseLight", "light_color"),
    ("LampColor", "light_color"),
    ("LightIntensity", "light_color"),
    ("LightRange", "light_range"),
    ("EyePos", "eye_position"),
    ("EyePosition", "eye_position"),
    ("CameraPosition", "eye_position"),
    ("vViewPosition", "eye_position"),
    ("g_vEyePt", "eye_position"),
    ("xCamPos", "eye_position"),
    ("CAMERAPOSITION", "eye_position"),
    ("AmbientColor", "ambient"),
    ("AmbientLight", "ambient"),
    ("LightAmbient", "ambient"),
    ("xAmbient", "ambient"),
    ("SpecularPower", "specular_power"),
    ("Shininess", "specular_power"),
    ("SpecExpon", "specular_power"),
    ("fSpecularPower", "specular_power"),
    ("SpecularColor", "specular_color"),
    ("LightSpecular", "specular_color"),
    ("DiffuseColor", "diffuse_color"),
    ("MaterialDiffuse", "diffuse_color"),
    ("g_MaterialDiffuseColor", "diffuse_color"),
    ("SurfaceColor", "diffuse_color"),
    ("fvDiffuse", "diffuse_color"),
    ("Tint", "color"),
    ("FogColor", "color"),
    ("ViewportSize", "viewport_size"),
    ("ScreenSize", "viewport_size"),
    ("VIEWPORTPIXELSIZE", "viewport_size"),
]


@pytest.mark.parametrize(("name", "kind"), ROLES)
def test_real_world_names_mean_their_role(name: str, kind: str) -> None:
    found = role_of(name)
    assert found is not None and found.kind == kind


@pytest.mark.parametrize(
    "name",
    [
        "Position",
        "Time",
        "LightViewProjection",
        "EyeDirection",
        "LightDirOffset",
        "Bumpiness",
        "EmissiveColor",  # light the surface gives off: zero when unset, as in XNA
        "GlowColor",
    ],
)
def test_near_misses_name_no_role(name: str) -> None:
    assert role_of(name) is None


def test_roles_carry_the_light_number_space_and_sense() -> None:
    assert role_of("Light1Pos").index == 1  # type: ignore[union-attr]
    assert role_of("LightPosView").space == "view"  # type: ignore[union-attr]
    assert role_of("DirToLight").toward is True  # type: ignore[union-attr]
    assert role_of("InvViewportSize").inverse is True  # type: ignore[union-attr]


TEXTURE_ROLES = [
    ("NormalMap", "normal"),
    ("BumpMap", "normal"),
    ("g_txNormalHeight", "normal"),
    ("HeightMap", "height"),
    ("DisplacementTexture", "height"),
    ("ParallaxMap", "height"),
    ("EnvironmentMap", "environment"),
    ("SkyboxTexture", "environment"),
    ("CubeMap", "environment"),
    ("SpecularMap", "specular"),
    ("GlossTexture", "specular"),
    ("ToonRamp", "ramp"),
    ("DiffuseMap", "color"),
    ("ColorTexture", "color"),
    ("AlbedoTex", "color"),
    ("xTexture", "color"),
    ("Noise", None),
    ("s0", None),
]


@pytest.mark.parametrize(("name", "role"), TEXTURE_ROLES)
def test_texture_names_mean_their_role(name: str, role: str | None) -> None:
    assert texture_role_of(name) == role


# ---- placeholders -----------------------------------------------------------------------------


def test_the_placeholders_by_role_and_sampler_type() -> None:
    checker, label = placeholder("color", "2D")
    assert label == "a placeholder checker" and checker.dimension == "2D"
    level = checker.levels[0]
    assert level.shape == (256, 256, 4) and len(checker.levels) == 9  # with its mip chain
    # light first, then dark: 0.8 and 0.35 of the gradient's colour there
    assert level[0, 0].tolist() == [51, 51, 204, 255]
    assert level[0, 32, 2] < 0.5 * level[0, 31, 2] and level[32, 0, 2] < 0.5 * level[31, 0, 2]
    assert placeholder(None, "2D")[0] is checker  # a name that says nothing: the checker too

    bumps, label = placeholder("normal", "2D")
    assert label == "placeholder bumps"
    expected = encode_normal_map(height_to_normal_map(bump_heights(), 8.0, "directx"))
    np.testing.assert_array_equal(bumps.levels[0], expected)
    normals = bumps.levels[0][..., :3] / 255.0 * 2 - 1
    assert np.allclose(np.linalg.norm(normals, axis=-1), 1, atol=0.02)
    # DirectX green: above a bump's top (smaller v) the normal leans up the image, y < 0
    assert normals[8, 16, 1] < -0.1 and normals[24, 16, 1] > 0.1

    heights = placeholder("height", "2D")[0].levels[0]
    np.testing.assert_array_equal(heights[..., 0], texels(bump_heights() * 255))
    assert placeholder("specular", "2D")[0].levels[0][0, 0].tolist() == [128, 128, 128, 255]

    sky, label = placeholder("color", "CUBE")  # any cube sampler gets the sky
    assert sky.dimension == "CUBE" and label.startswith("the sky cube")
    faces = ["px", "nx", "py", "ny", "pz", "nz"]
    for index, face in enumerate(faces):
        shipped = load_image(ROOT / "textures" / f"sky_{face}.png")
        np.testing.assert_array_equal(sky.levels[0][index], shipped)
    assert placeholder("height", "3D")[0].dimension == "3D"
    ramp = placeholder("ramp", "1D")[0]
    assert ramp.dimension == "1D" and np.all(np.diff(ramp.levels[0][0, :, 0].astype(int)) >= 0)
    assert placeholder(None, "1D")[1] == "placeholder stripes"


# ---- the code's conventions -------------------------------------------------------------------


def typed(source: str) -> Any:
    return compile_effect(SourceFile("t.fx", source)).typed


ROW_COLUMN = lines(
    "float4x4 WVP; float4x4 World; float4x4 View; float4x4 Proj; float4x4 Both;",
    "float4 VS(float4 p : POSITION0) : POSITION0 {",
    "  float4x4 wv = mul(World, View);",
    "  float4 a = mul(p, mul(wv, Proj)) + mul(WVP, p);",
    "  return a + mul(Both, p) + mul(p, Both); }",
    "float4 PS() : COLOR0 { return 1; }",
    TECHNIQUE,
)


def test_how_the_code_multiplies_each_matrix() -> None:
    assert matrix_orientations(typed(ROW_COLUMN)) == {
        "World": "row",  # through the local wv
        "View": "row",
        "Proj": "row",
        "WVP": "column",
        "Both": "both",
    }


def sense_of(body: str, extra: str = "") -> str | None:
    source = lines(
        "float3 LightDir;",
        extra,
        "float4 PS(float3 N : TEXCOORD0) : COLOR0 {",
        f"  {body} }}",
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
    )
    return light_senses(typed(source), ["LightDir"]).get("LightDir")


@pytest.mark.parametrize(
    ("body", "sense"),
    [
        ("return saturate(dot(N, LightDir));", "toward"),
        ("return saturate(dot(N, normalize(LightDir.xyz)));", "toward"),
        ("return saturate(dot(-LightDir, N));", "travel"),
        ("return dot(normalize(LightDir) * -1.f, N);", "travel"),
        ("float3 L = -normalize(LightDir); return dot(N, L);", "travel"),
        ("float3 R = reflect(-LightDir, N); return dot(N, LightDir) + dot(R, N);", "toward"),
        ("return dot(N, LightDir) + dot(N, -LightDir);", None),  # it says both
        ("return dot(N, normalize(LightDir + N));", None),  # a half vector: no sign
    ],
)
def test_the_sense_of_a_light_direction_from_its_dot_products(body: str, sense: str) -> None:
    assert sense_of(body) == sense


def test_the_sense_follows_the_varyings_a_vertex_shader_writes() -> None:
    source = lines(
        "float3 LightDir; float4x4 WVP;",
        "struct V2P { float4 Pos : POSITION0; float3 L : TEXCOORD1; float3 N : TEXCOORD0; };",
        "float4 PS(V2P i) : COLOR0 { return dot(normalize(i.N), normalize(i.L)); }",
        "V2P VS(float4 p : POSITION0, float3 n : NORMAL0) {",
        "  V2P o; o.Pos = mul(p, WVP); o.N = n; o.L = mul(-LightDir, (float3x3)WVP); return o; }",
        TECHNIQUE,
    )
    assert light_senses(typed(source), ["LightDir"]) == {"LightDir": "travel"}


# ---- the model --------------------------------------------------------------------------------

PS_ONLY = "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return float4(uv, 0, 1); }"


def model_of(*parts: str) -> str:
    return choose_model(compile_effect(SourceFile("m.fx", lines(*parts))))[0]


def test_the_model_for_a_pixel_shader_only_effect_is_the_quad() -> None:
    assert (
        model_of(PS_ONLY, "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }") == "quad"
    )


@pytest.mark.parametrize(
    ("vertex_shader", "model"),
    [
        ("float4 VS(float4 p : POSITION0) : POSITION0 { return p; }", "quad"),
        (  # SpriteBatch style: xy kept, z and w written
            "void VS(inout float2 uv : TEXCOORD0, float3 p : POSITION0, out float4 o : POSITION0)"
            " { o = float4(p.xy, 0, 1); }",
            "quad",
        ),
        (  # MonoGame's SpriteEffect: an unset MatrixTransform is identity in the rig
            "float4x4 MatrixTransform; float4 VS(float4 p : POSITION0) : POSITION0 "
            "{ return mul(p, MatrixTransform); }",
            "quad",
        ),
        (
            "float4x4 WorldViewProj; float4 VS(float4 p : POSITION0) : POSITION0 "
            "{ return mul(p, WorldViewProj); }",
            "sphere",
        ),
        (
            "float4x4 xWorld; float4x4 xView; float4x4 xProjection; float4 VS(float4 p : POSITION0)"
            " : POSITION0 { return mul(mul(mul(p, xWorld), xView), xProjection); }",
            "sphere",
        ),
        (
            "float4 VS(float4 p : POSITION0, out float s : PSIZE) : POSITION0 { s = 4; return p; }",
            "particles",
        ),
    ],
)
def test_the_model_follows_what_the_vertex_shader_does(vertex_shader: str, model: str) -> None:
    assert model_of(vertex_shader, PS_ONLY, TECHNIQUE) == model


# ---- filling in -------------------------------------------------------------------------------


def rig(tmp_path: Path, source: str, *, model: str = "sphere", **fields: Any) -> tuple[Any, dict]:
    """The effect `source` bound through the rig, and its bindings by parameter."""
    fx = tmp_path / "lab.fx"
    fx.write_text(source, encoding="utf-8")
    scene = one_model_scene(fx, model, size=(32, 32), **fields)
    compiled = compile_scene(scene)
    found: list[Any] = []
    effect = bind_effect(scene, compiled, load_content(scene, compiled), bindings=found)
    return effect, {b.parameter: b for b in found}


def reading(*names: str, declarations: str) -> str:
    """An effect whose pixel shader reads each of `names` (its first component)."""
    total = " + ".join(f"{n}.x" for n in names)
    return lines(
        declarations,
        "float4 VS(float4 p : POSITION0) : POSITION0 { return p; }",
        f"float4 PS() : COLOR0 {{ return float4({total}, 0, 0, 1); }}",
        TECHNIQUE,
    )


def test_sas_ranges_widgets_and_objects(tmp_path: Path) -> None:
    declarations = lines(
        "float Bumpiness < float UIMin = 0; float UIMax = 2; float UIStep = 0.3; >;",
        "float SpecularPower < float UIMin = 1; float UIMax = 16; >;",
        "int Steps < int UIMin = 1; int UIMax = 8; >;",
        'float4 Tint < string UIWidget = "Color"; >;',
        'float3 LampColor < string UIWidget = "color"; >;',
        'float4 Lamp0Pos : POSITION < string Object = "PointLight0"; string Space = "World"; >;',
        'float3 c7 < string UIName = "Light Direction"; >;',
        "float3 LightColor = {0.5, 0.25, 0.125};",  # a default: never touched
        "float4 Unread;",  # declared, not read: not touched
    )
    source = reading(
        "Bumpiness", "SpecularPower", "Steps", "Tint", "LampColor", "Lamp0Pos", "c7", "LightColor",
        declarations=declarations,
    )  # fmt: skip
    effect, found = rig(tmp_path, source)
    value = {p.name: p.value.tolist() for p in effect.parameters}
    assert value["Bumpiness"] == pytest.approx(0.9)  # the middle, 1, on the 0.3 grid
    assert (
        found["Bumpiness"].text
        == "Bumpiness ← 0.9 (the middle of UIMin..UIMax, on the UIStep grid)"
    )
    assert value["SpecularPower"] == 16  # 32, kept inside the range
    assert "kept inside UIMin..UIMax" in found["SpecularPower"].text
    assert value["Steps"] == 4
    assert value["Tint"] == [0.8, 0.8, 0.8, 1.0] and found["Tint"].by == "annotation"
    assert found["LampColor"].text == "LampColor ← white (UIWidget Color)"
    assert value["Lamp0Pos"] == [*KEY_LIGHT_POSITION, 1.0]
    assert found["Lamp0Pos"].by == "annotation" and "PointLight0" in found["Lamp0Pos"].text
    assert value["c7"] == pytest.approx(list(KEY_TOWARD))  # no code to tell: towards the light
    assert found["c7"].text.endswith("(UIName 'Light Direction'; its code does not show which "
                                     "way it points: towards the light)")  # fmt: skip
    assert value["LightColor"] == [0.5, 0.25, 0.125] and "LightColor" not in found
    assert value["Unread"] == [0, 0, 0, 0] and "Unread" not in found


def test_sas_semantics_name_material_colours_and_powers(tmp_path: Path) -> None:
    declarations = "float4 c0 : COLOR; float3 k1 : DIFFUSE; float p2 : SpecularPower;"
    effect, found = rig(tmp_path, reading("c0", "k1", "p2", declarations=declarations))
    assert effect.parameters["c0"].value.tolist() == [0.8, 0.8, 0.8, 1.0]
    assert found["c0"].text == "c0 ← light grey (by semantic COLOR)"
    assert effect.parameters["k1"].value.tolist() == [1.0, 1.0, 1.0]
    assert effect.parameters["p2"].value == 32 and found["p2"].by == "semantic"


def test_transforms_in_every_shape_and_packing(tmp_path: Path) -> None:
    source = reading(
        "WorldXf[3]", "WorldIT[0]", "WVP[3]", "Bones[1][0]",
        declarations=lines(
            "float4x3 WorldXf : World;",
            "column_major float3x3 WorldIT;",
            "row_major float4x4 WVP;",
            "float4x3 Bones[2];",
        ),
    )  # fmt: skip
    fx = tmp_path / "shapes.fx"
    fx.write_text(source, encoding="utf-8")
    moved = compose_world((2.0, 1.0, 1.0), (0.0, 30.0, 0.0), (0.5, 0.0, 0.0))
    scene = dataclasses.replace(one_model_scene(fx, "sphere"), models=(Model("sphere", moved),))
    compiled = compile_scene(scene)
    found: list[Any] = []
    effect = bind_effect(scene, compiled, load_content(scene, compiled), bindings=found)
    pose(effect, scene, moved)
    values = transform_values(moved, scene.camera, scene.size)
    value = {p.name: p.value for p in effect.parameters}
    # the logical matrix, whatever the packing: the runtime uploads values, not registers
    np.testing.assert_array_equal(value["WorldXf"], moved[:, :3])  # with the translation row
    np.testing.assert_array_equal(value["WorldIT"], values["WORLDINVERSETRANSPOSE"][:3, :3])
    np.testing.assert_array_equal(value["WVP"], values["WORLDVIEWPROJECTION"])
    np.testing.assert_array_equal(value["Bones"], np.tile(np.eye(4)[:, :3], (2, 1, 1)))
    assert [b.text for b in found] == [
        "WorldXf ← the model's World (by semantic WORLD)",
        "WorldIT ← inverse transpose of World (by name)",
        "WVP ← World·View·Projection (by name)",
        "Bones ← identity (it names no transform)",
    ]


def test_given_values_always_win(tmp_path: Path) -> None:
    source = reading("LightColor", "Ambient", declarations="float3 LightColor; float Ambient;")
    given = (Value("LightColor", np.array([0.0, 0.5, 0.0])),)
    effect, found = rig(tmp_path, source, values=given)
    assert effect.parameters["LightColor"].value.tolist() == [0.0, 0.5, 0.0]
    assert "LightColor" not in found and effect.parameters["Ambient"].value == 0.2


def test_strict_leaves_everything_unset(tmp_path: Path) -> None:
    source = reading("LightColor", declarations="float3 LightColor;")
    effect, found = rig(tmp_path, source, strict=True)
    assert found == {} and effect.parameters["LightColor"].value.tolist() == [0, 0, 0]


# ---- texture shaders --------------------------------------------------------------------------


def test_a_texture_shader_fills_every_texel_of_every_level(tmp_path: Path) -> None:
    source = lines(
        'texture Gradient < string function = "Fill"; int width = 8; int height = 4; >;',
        "sampler S = sampler_state { Texture = <Gradient>; };",
        "float4 Fill(float2 Pos : POSITION, float2 Size : PSIZE) : COLOR",
        "{ return float4(Pos.x, Pos.y, Size.x * 4, 1); }",
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv); }",
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
    )
    effect, found = rig(tmp_path, source, model="quad")
    data = effect.parameters["Gradient"].value
    assert [level.shape[:2] for level in data.levels] == [(4, 8), (2, 4), (1, 2), (1, 1)]
    x, y = np.meshgrid((np.arange(8) + 0.5) / 8, (np.arange(4) + 0.5) / 4)
    expected = np.stack([x, y, np.full_like(x, 0.5), np.ones_like(x)], axis=-1)
    np.testing.assert_array_equal(data.levels[0], texels(expected * 255))
    assert data.levels[1][0, 0].tolist() == [32, 64, 255, 255]  # (0.125, 0.25), size 1/4
    assert found["Gradient"].by == "texture shader"
    assert found["Gradient"].text == "Gradient ← Fill() evaluated over 8x4 texels (string function)"


def test_texture_shaders_for_volumes_cubes_and_scalars(tmp_path: Path) -> None:
    source = lines(
        'texture3D Volume < string function = "Cell"; float3 Dimensions = {4, 2, 2}; >;',
        'textureCUBE Sky < string function = "Direction"; int width = 4; >;',
        'texture Grey < string function = "Level"; >;',
        "sampler3D V = sampler_state { Texture = <Volume>; };",
        "samplerCUBE C = sampler_state { Texture = <Sky>; };",
        "sampler2D G = sampler_state { Texture = <Grey>; };",
        "float4 Cell(float3 p : POSITION) : COLOR { return float4(p, 1); }",
        "float4 Direction(float3 d : POSITION, float3 s : PSIZE) : COLOR",
        "{ return float4(d * 0.5 + 0.5, 1); }",
        "float Level(float2 p : POSITION) : COLOR { return p.x; }",
        "float4 PS(float3 uvw : TEXCOORD0) : COLOR0",
        "{ return tex3D(V, uvw) + texCUBE(C, uvw) + tex2D(G, uvw.xy); }",
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
    )
    effect, found = rig(tmp_path, source, model="quad")
    volume = effect.parameters["Volume"].value.levels[0]
    assert volume.shape == (2, 2, 4, 4)  # depth, height, width
    assert volume[1, 0, 3].tolist() == [223, 64, 191, 255]  # (0.875, 0.25, 0.75)
    cube = effect.parameters["Sky"].value
    assert cube.dimension == "CUBE" and cube.levels[0].shape == (6, 4, 4, 4)
    # +Z's top-left texel: u = t = -0.75, the direction (-0.75, 0.75, 1), as D3D lays faces
    assert cube.levels[0][4, 0, 0].tolist() == [32, 223, 255, 255]
    assert cube.levels[0][0, 1, 2, 0] == 255  # +X: x = 1 everywhere
    grey = effect.parameters["Grey"].value.levels[0]
    assert grey.shape == (64, 64, 4)  # no size: 64 a side, said so
    assert np.all(grey[..., 0] == grey[..., 3]) and grey[0, 63, 0] == 253
    assert "no size given, so 64 texels a side" in found["Grey"].text
    assert found["Sky"].guess == "Direction() evaluated over 4x4 texels per cube face"


def test_noise_is_smooth_gradient_noise_within_one(tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    for dims in (1, 2, 3, 4):
        points = rng.uniform(-300, 300, (4000, dims))
        values = noise(points)
        assert np.all(np.abs(values) <= 1) and values.std() > 0.1
        np.testing.assert_array_equal(noise(np.round(points)), 0)  # 0 on the lattice
        nearby = noise(points + 1e-4)
        assert np.abs(nearby - values).max() < 1e-3  # continuous
        np.testing.assert_array_equal(noise(points + 256), values)  # repeats every 256
    assert np.isnan(noise(np.array([[np.nan, 0.0]])))[0]
    source = lines(
        'texture Noise < string function = "GenerateNoise"; int width = 32; int height = 32; >;',
        "sampler S = sampler_state { Texture = <Noise>; };",
        "float4 GenerateNoise(float2 Pos : POSITION, float2 Size : PSIZE) : COLOR",
        "{ return 0.5 + 0.5 * noise(Pos * 4); }",
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv); }",
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
    )
    effect, found = rig(tmp_path, source, model="quad")
    level = effect.parameters["Noise"].value.levels[0].astype(np.float64)
    u = (np.arange(32) + 0.5) / 32 * 4
    x, y = np.meshgrid(u, u)
    expected = 0.5 + 0.5 * noise(np.stack([x.ravel(), y.ravel()], axis=1)).reshape(32, 32)
    np.testing.assert_array_equal(level[..., 0], texels(expected * 255))
    assert found["Noise"].by == "texture shader"


def test_a_texture_shader_that_cannot_run_falls_back_to_a_placeholder(tmp_path: Path) -> None:
    source = lines(
        'texture NormalMap < string function = "Missing"; >;',
        "sampler S = sampler_state { Texture = <NormalMap>; };",
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv); }",
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
    )
    _, found = rig(tmp_path, source, model="quad")
    assert found["NormalMap"].by == "placeholder"
    assert found["NormalMap"].text == (
        "NormalMap ← placeholder bumps (texture function 'Missing' cannot be evaluated: the "
        "effect has no function 'Missing'; by name: normal)"
    )


# ---- resources --------------------------------------------------------------------------------


def textured(resource: str) -> str:
    return lines(
        f'texture DiffuseMap < string ResourceName = "{resource}"; string ResourceType = "2D"; >;',
        "sampler S = sampler_state { Texture = <DiffuseMap>; };",
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv); }",
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
    )


def swatch(path: Path, rgb: tuple[int, int, int]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.full((4, 4, 3), rgb, dtype=np.uint8)).save(path)


@pytest.mark.parametrize(
    ("resource", "found_as", "said"),
    [
        (r"Textures\\Brick.PNG", "textures/brick.png", "(ResourceName)"),  # Windows' case and \
        ("brick.dds", "brick.png", "(ResourceName 'brick.dds': the .png of that name)"),
        (r"..\\..\\Media\\brick.png", "brick.png", "its file name, beside the effect)"),
    ],
)
def test_a_resource_beside_the_effect_is_loaded(
    tmp_path: Path, resource: str, found_as: str, said: str
) -> None:
    swatch(tmp_path / "textures" / "brick.png", (10, 200, 30))
    swatch(tmp_path / "brick.png", (200, 10, 30))
    effect, found = rig(tmp_path, textured(resource), model="quad")
    expected = (10, 200, 30) if found_as.startswith("textures") else (200, 10, 30)
    assert effect.parameters["DiffuseMap"].value.levels[0][0, 0, :3].tolist() == list(expected)
    assert found["DiffuseMap"].by == "resource"
    assert found["DiffuseMap"].text.startswith(f"DiffuseMap ← {found_as} beside the effect ")
    assert found["DiffuseMap"].text.endswith(said)


def test_a_missing_or_unreadable_resource_is_said_and_a_placeholder_drawn(tmp_path: Path) -> None:
    (tmp_path / "broken.dds").write_bytes(b"DDS not really")
    _, found = rig(tmp_path, textured("broken.dds"), model="quad")
    assert found["DiffuseMap"].by == "placeholder"
    assert found["DiffuseMap"].text.startswith(
        "DiffuseMap ← a placeholder checker (ResourceName 'broken.dds' cannot be read: "
        "cannot load texture"
    )
    _, found = rig(tmp_path, textured("missing.dds"), model="quad")
    assert found["DiffuseMap"].text == (
        "DiffuseMap ← a placeholder checker (ResourceName 'missing.dds': it is not beside the "
        "effect, and no 'missing' image is beside it; by name: color)"
    )
    assert resource_file("C:\\Art\\brick.png", tmp_path)[0] is None  # nothing outside is read


# ---- the command line -------------------------------------------------------------------------

LAB = lines(
    "float4x4 matWorldViewProj;",
    "float4x4 xWorld;",
    "float3 vLightDirection;",
    "float4 g_LightColor;",
    "float3 AmbientColour;",
    "float3 vEyePosition;",
    "float fShininess;",
    "texture DiffuseMap;",
    "sampler DiffuseSampler = sampler_state { Texture = <DiffuseMap>; MipFilter = Linear; "
    "MinFilter = Linear; MagFilter = Linear; };",
    "texture NormalMap;",
    "sampler BumpSampler = sampler_state { Texture = <NormalMap>; };",
    "struct V2P { float4 Pos : POSITION0; float2 UV : TEXCOORD0; float3 N : TEXCOORD1; "
    "float3 P : TEXCOORD2; };",
    "V2P VS(float4 p : POSITION0, float3 n : NORMAL0, float2 uv : TEXCOORD0) {",
    "  V2P o; o.Pos = mul(p, matWorldViewProj); o.UV = uv;",
    "  o.N = mul(n, (float3x3)xWorld); o.P = mul(p, xWorld).xyz; return o; }",
    "float4 PS(V2P i) : COLOR0 {",
    "  float3 bump = tex2D(BumpSampler, i.UV).xyz * 2 - 1;",
    "  float3 N = normalize(normalize(i.N) + 0.3 * bump);",
    "  float3 L = -normalize(vLightDirection);",
    "  float3 V = normalize(vEyePosition - i.P);",
    "  float s = pow(saturate(dot(reflect(-L, N), V)), fShininess);",
    "  float3 c = tex2D(DiffuseSampler, i.UV).rgb * (AmbientColour + saturate(dot(N, L)) * "
    "g_LightColor.rgb) + s;",
    "  return float4(c, 1); }",
    TECHNIQUE,
)
# The same effect with the names XNA's content pipeline and the scene set by themselves.
XNA_NAMES = {
    "matWorldViewProj": "WorldViewProjection",
    "xWorld": "World",
    "vEyePosition": "EyePosition",
}


@pytest.fixture()
def lab(tmp_path: Path) -> Path:
    path = tmp_path / "lab.fx"
    path.write_text(LAB, encoding="utf-8")
    return path


def test_render_lists_every_guess_and_json_has_them(
    lab: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "lab.png"
    assert main(["render", str(lab), "--size", "32x32", "-o", str(out)]) == 0
    captured = capsys.readouterr()
    assert captured.out == f"{out}\n"
    notes = captured.err.splitlines()
    assert notes == [
        "note: no --model: the vertex shader transforms positions, so the effect draws the "
        "built-in sphere (--model sphere)",
        "note: matWorldViewProj ← World·View·Projection (by name)",
        "note: xWorld ← the model's World (by name)",
        "note: vLightDirection ← the key light's direction of travel, from the upper left front "
        "(by name; the effect's dot products take it negated)",
        "note: g_LightColor ← white (by name)",
        "note: AmbientColour ← a moderate grey (0.2) (by name)",
        "note: vEyePosition ← the camera at (0, 0, 3) (by name)",
        "note: fShininess ← 32 (by name)",
        "note: DiffuseMap ← a placeholder checker (by name: color)",
        "note: NormalMap ← placeholder bumps (by name: normal)",
    ]
    assert main(["render", str(lab), "--size", "32x32", "-o", str(out), "--json"]) == 0
    captured = capsys.readouterr()
    data = json.loads(captured.out)
    assert data["output"] == str(out)
    assert [b["text"] for b in data["bindings"]] == [line[len("note: ") :] for line in notes]
    assert data["bindings"][0] == {
        "parameter": None,
        "guess": "the built-in sphere",
        "by": "model",
        "text": notes[0][len("note: ") :],
    }
    assert all(b["by"] in BY for b in data["bindings"])
    assert main(["render", str(lab), "--size", "32x32", "-o", str(out), "-q"]) == 0
    assert capsys.readouterr().err == ""


def test_strict_renders_as_xna_leaves_it(
    lab: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "strict.png"
    assert main(["render", str(lab), "--strict", "-o", str(out)]) == 1
    assert "render --strict needs --model" in capsys.readouterr().err
    command = ["render", str(lab), "--model", "sphere", "--size", "32x32", "--strict"]
    assert main([*command, "-o", str(out)]) == 0
    # WorldViewProjection is zero: every vertex at the origin, nothing drawn, and said so
    err = capsys.readouterr().err
    assert "note:" not in err, "--strict still guessed"
    assert "warning E0004: the position transform is zero: 'matWorldViewProj'" in err, err
    image = np.asarray(Image.open(out))
    assert np.all(image[..., :3] == (100, 149, 237))
    scene = tmp_path / "lab.toml"
    scene.write_text('effect = "lab.fx"\nstrict = true\n[[model]]\npath = "sphere"\n')
    assert main(["render", str(scene), "--size", "32x32", "-o", str(tmp_path / "s.png")]) == 0
    np.testing.assert_array_equal(np.asarray(Image.open(tmp_path / "s.png")), image)
    scene.write_text('effect = "lab.fx"\nstrict = "yes"\n[[model]]\npath = "sphere"\n')
    assert main(["render", str(scene), "-o", str(tmp_path / "x.png")]) == 1
    assert "'strict' must be true or false, not \"yes\"" in capsys.readouterr().err
    assert main(["render", str(tmp_path), "--strict", "-o", str(tmp_path / "all")]) == 1
    assert "--strict cannot be used with a folder of scene files" in capsys.readouterr().err


def test_unconventional_names_draw_what_xna_names_with_every_value_given_draw(
    ctx: Any, lab: Path, tmp_path: Path
) -> None:
    rigged = one_model_scene(lab, "sphere", size=(64, 64))
    image = render_scene(rigged, ctx=ctx)
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 100  # lit, textured, bumped
    xna = LAB
    for name, xna_name in XNA_NAMES.items():
        xna = xna.replace(name, xna_name)
    (tmp_path / "xna.fx").write_text(xna, encoding="utf-8")
    given = {
        "vLightDirection": -np.asarray(KEY_TOWARD),
        "g_LightColor": np.ones(4),
        "AmbientColour": np.full(3, 0.2),
        "fShininess": np.array(32.0),
    }
    explicit = one_model_scene(
        tmp_path / "xna.fx",
        "sphere",
        size=(64, 64),
        strict=True,
        values=tuple(Value(n, v) for n, v in given.items()),
    )
    compiled = compile_scene(explicit)
    content = load_content(explicit, compiled)
    effect = bind_effect(explicit, compiled, content, ctx)
    for name, role in (("DiffuseMap", "color"), ("NormalMap", "normal")):
        effect.parameters[name].set_value(placeholder(role, "2D")[0])
    np.testing.assert_array_equal(image, draw_scene(explicit, effect, content))


def test_the_reference_renderer_sees_the_same_bindings(ctx: Any, lab: Path) -> None:
    scene = one_model_scene(lab, "sphere", size=(64, 64))
    gl = render_scene(scene, ctx=ctx).astype(np.float64) / 255
    reference = render_scene(dataclasses.replace(scene, renderer="reference")) / 255
    difference = np.abs(gl - reference)
    assert difference.mean() <= 0.5 / 255
    assert (difference.max(axis=2) > 4 / 255).mean() <= 0.002


def test_an_effect_written_mul_m_v_gets_the_transposes(ctx: Any, lab: Path, tmp_path: Path) -> None:
    column = LAB.replace("mul(p, matWorldViewProj)", "mul(matWorldViewProj, p)")
    column = column.replace("mul(n, (float3x3)xWorld)", "mul((float3x3)xWorld, n)")
    column = column.replace("mul(p, xWorld)", "mul(xWorld, p)")
    (tmp_path / "column.fx").write_text(column, encoding="utf-8")
    row = render_scene(one_model_scene(lab, "sphere", size=(48, 48)), ctx=ctx)
    turned = render_scene(one_model_scene(tmp_path / "column.fx", "sphere", size=(48, 48)), ctx=ctx)
    assert np.abs(row.astype(int) - turned).max() <= 1
    _, found = rig(tmp_path, column)
    assert found["matWorldViewProj"].text == (
        "matWorldViewProj ← World·View·Projection, transposed (by name; the effect writes "
        "mul(M, v))"
    )


def test_fxcompat_render_takes_strict_and_draws_what_the_command_draws(
    ctx: Any, fxcompat_render: Any, lab: Path, tmp_path: Path
) -> None:
    for flags in ([], ["--strict"]):
        out = tmp_path / f"cli{len(flags)}.png"
        command = ["render", str(lab), "--model", "sphere", "--size", "40x40", *flags]
        assert main([*command, "-o", str(out)]) == 0
        if flags:  # strict: the zero transform draws nothing, and the plugin says why
            with pytest.warns(FxcompatWarning) as said:
                image = fxcompat_render(lab, model="sphere", size=(40, 40), strict=True)
            assert any("E0004: the position transform is zero" in str(w.message) for w in said)
        else:
            image = fxcompat_render(lab, model="sphere", size=(40, 40))
        np.testing.assert_array_equal(image, np.asarray(Image.open(out).convert("RGBA")))


def test_scenes_set_what_they_need_so_the_rig_changes_none(ctx: Any) -> None:
    for scene_file in sorted((ROOT / "scenes").glob("*.toml")):
        scene = dataclasses.replace(load_scene(scene_file), size=(48, 48))
        strict = render_scene(dataclasses.replace(scene, strict=True), ctx=ctx)
        np.testing.assert_array_equal(render_scene(scene, ctx=ctx), strict, err_msg=scene_file.name)


def test_a_blur_s_unset_weights_keep_the_texture(tmp_path: Path) -> None:
    """A post-processing blur whose host fills the taps per draw: the rig gives its weights
    1/N each (a box filter), which keeps the texture as it is whatever the offsets; a name
    that is no filter's (BoneWeights) is left alone."""
    source = lines(
        "sampler Source : register(s0);",
        "float2 TapOffsets[5];",
        "float TapWeights[5];",
        "float BoneWeights[3];",
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 {",
        "    float4 sum = BoneWeights[0];",
        "    for (int i = 0; i < 5; i++) sum += TapWeights[i] * tex2D(Source, uv + TapOffsets[i]);",
        "    return sum;",
        "}",
        "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
    )
    effect, found = rig(tmp_path, source, model="quad")
    np.testing.assert_allclose(effect.parameters["TapWeights"].value, np.full(5, 0.2))
    assert found["TapWeights"].text == (
        "TapWeights ← equal weights 1/5 (a box filter) (by name: a filter's weights)"
    )
    assert "BoneWeights" not in found and "TapOffsets" not in found


def test_the_colour_placeholder_has_colours_to_work_on() -> None:
    """The checker of an unnamed or colour texture runs over a gradient: a grey-scale or
    threshold effect on it still shows many colours, and its corners tell u from v."""
    texture, name = placeholder(None, "2D")
    rgba = texture.levels[0]
    assert name == "a placeholder checker"
    assert len(np.unique(rgba.reshape(-1, 4), axis=0)) >= 64
    top_right, bottom_left = rgba[0, -1, :3].astype(int), rgba[-1, 0, :3].astype(int)
    assert top_right[0] > top_right[1] and bottom_left[1] > bottom_left[0]  # red along u
