"""The effect model: typed render and sampler states, parameter defaults, storage, annotations.

Each case is a small effect written inline; `model()` runs preprocess, parse, check and
`effect.build` and returns the model with the builder's diagnostics.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fxcompat.compiler import compile_effect
from fxcompat.constvalue import FLOAT, Value
from fxcompat.diagnostics import Code, DiagnosticSink, FxError, Severity
from fxcompat.effect import Color, EffectModel, Reference, build
from fxcompat.effect.states import RENDER_STATES, filter_parts, normalize, render_state
from fxcompat.parse import parse
from fxcompat.preprocess import preprocess
from fxcompat.runtime.states import resolve_pass_states, resolve_sampler
from fxcompat.source import SourceFile
from fxcompat.typecheck import check
from tests.effects import PASS_THROUGH_VS, WHITE_PS, lines

SHADERS = "\n" + lines(PASS_THROUGH_VS, WHITE_PS)


def effect(globals_: str = "", states: str = "") -> str:
    """An effect with `globals_` and one pass T/P setting `states` after its two shaders."""
    return (
        globals_
        + SHADERS
        + "technique T { pass P {\n"
        + "VertexShader = compile vs_2_0 VS();\nPixelShader = compile ps_2_0 PS();\n"
        + states
        + "\n} }\n"
    )


def model(text: str) -> tuple[EffectModel, DiagnosticSink]:
    sink = DiagnosticSink()
    typed = check(parse(preprocess(SourceFile("t.fx", text))))
    return build(typed, sink, "t"), sink


def clean(text: str) -> EffectModel:
    """The model of `text`, asserting the builder reported nothing."""
    built, sink = model(text)
    assert sink.items == [], [d.render() for d in sink.items]
    return built


def states_of(text: str, states: str) -> dict[str, object]:
    built = clean(effect(text, states))
    return {
        s.name + ("" if s.index is None else f"[{s.index}]"): s.value
        for s in built.techniques[0].passes[0].states
    }


# ---- render states -------------------------------------------------------------------------


def test_render_states_get_typed_values() -> None:
    values = states_of(
        "texture Tex; sampler2D S = sampler_state { Texture = <Tex>; };",
        """
        ZEnable = true; ZWriteEnable = FALSE; ZFunc = LessEqual;
        AlphaBlendEnable = 1; SrcBlend = SrcAlpha; DestBlend = InvSrcAlpha; BlendOp = RevSubtract;
        SeparateAlphaBlendEnable = true; SrcBlendAlpha = One; DestBlendAlpha = Zero;
        BlendOpAlpha = Max; BlendFactor = 0x80FF0000;
        AlphaTestEnable = true; AlphaFunc = Greater; AlphaRef = 0x80;
        CullMode = CW; FillMode = Wireframe; ShadeMode = Flat;
        DepthBias = -0.0005; SlopeScaleDepthBias = 2 * 0.5;
        StencilEnable = true; StencilFunc = Always; StencilPass = Replace; StencilFail = Keep;
        StencilZFail = IncrSat; StencilRef = 3; StencilMask = 0xFFFFFFFF; StencilWriteMask = 255;
        TwoSidedStencilMode = true; CCW_StencilFunc = Never; CCW_StencilPass = Decr;
        PointSize = 4; PointSpriteEnable = true; Lighting = false; FogEnable = false;
        SRGBWriteEnable = true; DitherEnable = false; Clipping = true; ScissorTestEnable = true;
        MultiSampleAntiAlias = false;
        Sampler[0] = (S); Texture[1] = <Tex>; MinFilter[1] = Point; AddressU[1] = Clamp;
        """,
    )
    assert values == {
        "ZEnable": True,
        "ZWriteEnable": False,
        "ZFunc": "lessequal",
        "AlphaBlendEnable": True,
        "SrcBlend": "srcalpha",
        "DestBlend": "invsrcalpha",
        "BlendOp": "revsubtract",
        "SeparateAlphaBlendEnable": True,
        "SrcBlendAlpha": "one",
        "DestBlendAlpha": "zero",
        "BlendOpAlpha": "max",
        "BlendFactor": Color(1.0, 0.0, 0.0, 128 / 255),
        "AlphaTestEnable": True,
        "AlphaFunc": "greater",
        "AlphaRef": 128,
        "CullMode": "cw",
        "FillMode": "wireframe",
        "ShadeMode": "flat",
        "DepthBias": -0.0005,
        "SlopeScaleDepthBias": 1.0,
        "StencilEnable": True,
        "StencilFunc": "always",
        "StencilPass": "replace",
        "StencilFail": "keep",
        "StencilZFail": "incrsat",
        "StencilRef": 3,
        "StencilMask": 0xFFFFFFFF,
        "StencilWriteMask": 255,
        "TwoSidedStencilMode": True,
        "CCW_StencilFunc": "never",
        "CCW_StencilPass": "decr",
        "PointSize": 4.0,
        "PointSpriteEnable": True,
        "Lighting": False,
        "FogEnable": False,
        "SRGBWriteEnable": True,
        "DitherEnable": False,
        "Clipping": True,
        "ScissorTestEnable": True,
        "MultiSampleAntiAlias": False,
        "Sampler[0]": Reference("S", "sampler"),
        "Texture[1]": Reference("Tex", "texture"),
        "MinFilter[1]": "point",
        "AddressU[1]": "clamp",
    }


def test_state_names_and_values_are_case_insensitive_and_keep_the_text() -> None:
    built = clean(effect(states="cullmode = none; ALPHABLENDENABLE = TRUE; zfunc = LESS_EQUAL;"))
    p = built.techniques[0].passes[0]
    assert [s.name for s in p.states] == ["CullMode", "AlphaBlendEnable", "ZFunc"]
    cull = p.state("CULLMODE")
    assert cull is not None and cull.value == "none" and cull.text == "none"
    assert cull.type is not None and cull.type.name == "D3DCULL"
    assert p.state("zfunc").value == "lessequal"  # type: ignore[union-attr]


@pytest.mark.parametrize(
    ("state", "expected"),
    [
        ("CullMode = 1", "none"),
        ("CullMode = 2", "cw"),
        ("CullMode = 3", "ccw"),
        ("SrcBlend = 5", "srcalpha"),
        ("ZFunc = 4", "lessequal"),
        ("FillMode = 3", "solid"),
        ("StencilPass = 3", "replace"),
    ],
)
def test_enums_accept_their_d3d_numbers(state: str, expected: str) -> None:
    name = state.split()[0]
    assert states_of("", state + ";")[name] == expected


@pytest.mark.parametrize(
    ("value", "flags"),
    [
        ("Red | Green", {"red", "green"}),
        ("RED|green|Blue|ALPHA", {"red", "green", "blue", "alpha"}),
        ("0xF", {"red", "green", "blue", "alpha"}),
        ("5", {"red", "blue"}),
        ("All", {"red", "green", "blue", "alpha"}),
        ("0", set()),
        ("None", set()),
        ("true", {"red", "green", "blue", "alpha"}),
        ("Alpha | 1", {"red", "alpha"}),
    ],
)
def test_color_write_enable_is_a_flag_set(value: str, flags: set[str]) -> None:
    values = states_of("", f"ColorWriteEnable = {value}; ColorWriteEnable3 = {value};")
    assert values["ColorWriteEnable"] == frozenset(flags)
    assert values["ColorWriteEnable3"] == frozenset(flags)


def test_an_unknown_state_is_a_warning_naming_it_and_is_kept() -> None:
    built, sink = model(effect(states="Foo = 3;\nCullMode = None;"))
    (warning,) = sink.items
    assert warning.severity is Severity.WARNING and warning.code is Code.UNSUPPORTED
    assert warning.message == "unknown render state 'Foo'"
    assert warning.span is not None and warning.span.line == 7
    foo = built.techniques[0].passes[0].states[0]
    assert (foo.name, foo.value, foo.known) == ("Foo", 3, False)


@pytest.mark.parametrize(
    ("state", "code", "words"),
    [
        ("CullMode = Sideways", Code.UNDECLARED, ["'CullMode'", "None, CW or CCW"]),
        ("CullMode = 7", Code.TYPE_MISMATCH, ["'CullMode'", "D3D numbers 1-3"]),
        ("ZEnable = 2", Code.TYPE_MISMATCH, ["'ZEnable'", "true or false"]),
        ("ColorWriteEnable = Red | Purple", Code.UNDECLARED, ["Red, Green, Blue, Alpha"]),
        ("ColorWriteEnable = 16", Code.TYPE_MISMATCH, ["bits 0x10"]),
        ("SrcBlend = true", Code.TYPE_MISMATCH, ["'SrcBlend'", "InvSrcAlpha"]),
        ("StencilRef = 1.5", Code.TYPE_MISMATCH, ["'StencilRef'", "not an integer"]),
        ("DepthBias = Bias", Code.UNDECLARED, ["'DepthBias'", "a float constant"]),
        ("DepthBias = <Tex>", Code.TYPE_MISMATCH, ["'Tex' is a texture", "a float constant"]),
        ("BlendFactor = float2(1, 0)", Code.TYPE_MISMATCH, ["3 or 4 components"]),
        ("Texture[0] = <Nope>", Code.UNDECLARED, ["'Texture'", "<TextureName>"]),
        ("Sampler[0] = (Tex)", Code.TYPE_MISMATCH, ["not a sampler"]),
        ("CullMode[0] = None", Code.BAD_INDEX, ["takes no index"]),
        ("Texture[300] = <Tex>", Code.INDEX_OUT_OF_BOUNDS, ["0-260"]),
    ],
)
def test_a_bad_value_is_an_error_naming_the_state_and_the_allowed_values(
    state: str, code: Code, words: list[str]
) -> None:
    _, sink = model(effect("texture Tex;", f"        {state};"))
    (error,) = sink.errors
    assert error.code is code
    for word in words:
        assert word in error.message
    assert error.span is not None and (error.span.line, error.span.col) == (7, 9)


def test_a_bad_value_stops_compilation_with_a_located_fxc_style_message(tmp_path: Path) -> None:
    path = tmp_path / "bad.fx"
    path.write_text(effect(states="    SrcBlend = Everything;"), encoding="utf-8")
    with pytest.raises(FxError) as info:
        compile_effect(path)
    text = str(info.value)
    assert (
        "bad.fx(7,5): error X3004: invalid value 'Everything' for render state 'SrcBlend'" in text
    )
    assert "expected Zero, One, SrcColor" in text
    assert "\n        SrcBlend = Everything;\n        ^~~~~~~~" in text


def test_a_state_naming_a_parameter_is_bound_to_it() -> None:
    values = states_of(
        "int Ref = 128; bool Blend = true;", "AlphaRef = <Ref>; AlphaBlendEnable = (Blend);"
    )
    assert values == {
        "AlphaRef": Reference("Ref", "parameter"),
        "AlphaBlendEnable": Reference("Blend", "parameter"),
    }


def test_a_state_reads_the_value_of_a_constant_global() -> None:
    values = states_of(
        "static const int REF = 0x40; static const float BIAS = -0.5;",
        "AlphaRef = REF * 2; DepthBias = BIAS; StencilRef = (REF);",
    )
    assert values == {"AlphaRef": 128, "DepthBias": -0.5, "StencilRef": 64}


def test_fixed_function_and_texture_stage_states_are_typed() -> None:
    values = states_of(
        "float4x4 W; float4 Diffuse;",
        """
        ColorOp[0] = Modulate; ColorArg1[0] = Texture | Complement; TexCoordIndex[1] = 1;
        TextureTransformFlags[0] = Count2 | Projected; Wrap0 = U | V;
        LightEnable[2] = true; LightType[2] = Directional; LightDirection[2] = float3(0, -1, 0);
        MaterialDiffuse = (Diffuse); WorldTransform[0] = <W>; FogColor = 0xFF808080;
        """,
    )
    assert values["ColorOp[0]"] == "modulate"
    assert values["ColorArg1[0]"] == 2 | 16
    assert values["TextureTransformFlags[0]"] == 2 | 256
    assert values["Wrap0"] == frozenset({"u", "v"})
    assert values["LightType[2]"] == "directional"
    assert values["LightDirection[2]"] == (0.0, -1.0, 0.0)
    assert values["MaterialDiffuse"] == Reference("Diffuse", "parameter")
    assert values["WorldTransform[0]"] == Reference("W", "parameter")
    assert values["FogColor"] == Color(128 / 255, 128 / 255, 128 / 255, 1.0)


def test_every_state_the_brief_names_is_in_the_table() -> None:
    names = (
        "ZEnable ZWriteEnable ZFunc AlphaBlendEnable SrcBlend DestBlend BlendOp "
        "SeparateAlphaBlendEnable SrcBlendAlpha DestBlendAlpha BlendOpAlpha BlendFactor "
        "ColorWriteEnable ColorWriteEnable1 ColorWriteEnable2 ColorWriteEnable3 AlphaTestEnable "
        "AlphaFunc AlphaRef CullMode FillMode ShadeMode DepthBias SlopeScaleDepthBias "
        "ScissorTestEnable MultiSampleAntiAlias StencilEnable StencilFunc StencilPass "
        "StencilFail StencilZFail StencilRef StencilMask StencilWriteMask TwoSidedStencilMode "
        "CCW_StencilFunc CCW_StencilPass CCW_StencilFail CCW_StencilZFail PointSize "
        "PointSpriteEnable Lighting FogEnable SRGBWriteEnable DitherEnable Clipping Sampler "
        "Texture MinFilter MagFilter MipFilter AddressU AddressV AddressW BorderColor"
    ).split()
    missing = [n for n in names if render_state(n) is None]
    assert missing == []
    assert all(normalize(s.name) == key for key, s in RENDER_STATES.items())


# ---- sampler states ------------------------------------------------------------------------


def test_sampler_fields_are_typed() -> None:
    built = clean(
        effect(
            """
            texture2D Tex;
            sampler2D S = sampler_state {
                Texture = (Tex); MinFilter = Anisotropic; MagFilter = LINEAR; MipFilter = None;
                AddressU = Wrap; AddressV = Border; AddressW = MirrorOnce;
                BorderColor = 0x80FF0000; MaxAnisotropy = 8; MaxMipLevel = 2;
                MipLODBias = -0.5; SRGBTexture = true; MaxLOD = 4; MinLOD = 1;
            };
            """
        )
    )
    s = built.samplers["S"]
    assert s.texture == "Tex" and s.reduction is None
    assert s.states == {
        "MinFilter": "anisotropic",
        "MagFilter": "linear",
        "MipFilter": "none",
        "AddressU": "wrap",
        "AddressV": "border",
        "AddressW": "mirroronce",
        "BorderColor": Color(1.0, 0.0, 0.0, 128 / 255),
        "MaxAnisotropy": 8,
        "MaxMipLevel": 2,
        "MipMapLodBias": -0.5,
        "SRGBTexture": True,
        "MaxLOD": 4.0,
        "MinLOD": 1.0,
    }
    assert [f.text for f in s.fields][:2] == ["Tex", "Anisotropic"]
    settings = resolve_sampler(s)
    assert settings.anisotropy == 8.0 and settings.border == (1.0, 0.0, 0.0, 128 / 255)


def test_border_color_as_a_float4() -> None:
    built = clean(effect("sampler2D S = sampler_state { BorderColor = float4(0, 0.5, 1, 1); };"))
    assert built.samplers["S"].states["BorderColor"] == Color(0.0, 0.5, 1.0, 1.0)


@pytest.mark.parametrize(
    ("name", "parts"),
    [
        ("MIN_MAG_MIP_POINT", ("point", "point", "point", None)),
        ("MIN_MAG_MIP_LINEAR", ("linear", "linear", "linear", None)),
        ("MIN_MAG_POINT_MIP_LINEAR", ("point", "point", "linear", None)),
        ("MIN_POINT_MAG_LINEAR_MIP_POINT", ("point", "linear", "point", None)),
        ("MIN_POINT_MAG_MIP_LINEAR", ("point", "linear", "linear", None)),
        ("MIN_LINEAR_MAG_MIP_POINT", ("linear", "point", "point", None)),
        ("MIN_LINEAR_MAG_POINT_MIP_LINEAR", ("linear", "point", "linear", None)),
        ("MIN_MAG_LINEAR_MIP_POINT", ("linear", "linear", "point", None)),
        ("ANISOTROPIC", ("anisotropic", "anisotropic", "linear", None)),
        ("COMPARISON_MIN_MAG_MIP_LINEAR", ("linear", "linear", "linear", "comparison")),
        ("COMPARISON_ANISOTROPIC", ("anisotropic", "anisotropic", "linear", "comparison")),
        ("MAXIMUM_MIN_MAG_MIP_POINT", ("point", "point", "point", "maximum")),
        ("Linear", ("linear", "linear", "linear", None)),
    ],
)
def test_d3d10_filter_names_map_to_min_mag_mip(name: str, parts: tuple[str, ...]) -> None:
    assert filter_parts(name) == parts
    built = clean(effect(f"SamplerState S = sampler_state {{ Filter = {name}; }};"))
    s = built.samplers["S"]
    assert (s.states["MinFilter"], s.states["MagFilter"], s.states["MipFilter"]) == parts[:3]
    assert s.reduction == parts[3]


def test_d3d10_sampler_state_and_texture2d_declarations() -> None:
    built = clean(
        effect(
            """
            Texture2D Diffuse;
            SamplerState Linear {
                Filter = MIN_MAG_MIP_LINEAR; AddressU = WRAP; AddressV = MIRROR;
            };
            SamplerComparisonState Shadow {
                Filter = COMPARISON_MIN_MAG_LINEAR_MIP_POINT; ComparisonFunc = LESS_EQUAL;
                AddressU = BORDER; BorderColor = float4(1, 1, 1, 1);
            };
            """
        )
    )
    assert list(built.textures) == ["Diffuse"]
    linear, shadow = built.samplers["Linear"], built.samplers["Shadow"]
    assert linear.texture is None
    assert linear.states["MipFilter"] == "linear" and linear.states["AddressV"] == "mirror"
    assert shadow.reduction == "comparison" and shadow.states["ComparisonFunc"] == "lessequal"
    assert shadow.states["MipFilter"] == "point"


def test_later_sampler_fields_override_what_filter_set() -> None:
    built = clean(effect("sampler2D S = sampler_state { Filter = Linear; MipFilter = Point; };"))
    assert built.samplers["S"].states["MipFilter"] == "point"


def test_bad_sampler_fields() -> None:
    _, sink = model(
        effect(
            """
            texture T;
            sampler2D A = sampler_state { MinFilter = Blurry; };
            sampler2D B = sampler_state { Texture = <Missing>; };
            sampler2D C = sampler_state { Foo = 1; Filter = MIN_MAG_LINEAR; };
            """
        )
    )
    messages = [(d.severity, d.code, d.message) for d in sink.items]
    assert messages[0][:2] == (Severity.ERROR, Code.UNDECLARED)
    assert "sampler state 'MinFilter'" in messages[0][2] and "Anisotropic" in messages[0][2]
    assert messages[1][:2] == (Severity.ERROR, Code.UNDECLARED)
    assert "sampler state 'Texture'" in messages[1][2]
    assert messages[2] == (Severity.WARNING, Code.UNSUPPORTED, "unknown sampler state 'Foo'")
    assert messages[3][0] is Severity.ERROR and "D3D10 filter" in messages[3][2]


def test_every_sampler_is_listed_with_the_texture_it_reads() -> None:
    built = clean(
        effect(
            "texture A; texture B; sampler2D SA = sampler_state { texture = <A>; };\n"
            "sampler2D Bare; samplerCUBE SB = sampler_state { Texture = (B); };"
        )
    )
    assert {n: s.texture for n, s in built.samplers.items()} == {
        "SA": "A",
        "Bare": None,
        "SB": "B",
    }
    assert list(built.textures) == ["A", "B"]
    assert all(built.parameters[n].is_sampler for n in built.samplers)


# ---- parameters ----------------------------------------------------------------------------


def test_parameter_defaults_are_evaluated_as_constants() -> None:
    built = clean(
        effect(
            """
            static const float PI = 3.14159265358979;
            float Neg = -2.5;
            float Sum = 1 + 2 * 3 - 8 / 4;
            float TwoPi = PI * 2;
            float3 Dir = normalize(float3(1, 1, 0));
            float Angle = radians(90);
            float4 Splat = 0.5;
            float2 Pairs[3] = { float2(1, 2), {3, 4}, -5, 6 };
            float4x4 Scale = { 2, 0, 0, 0,  0, 3, 0, 0,  0, 0, 4, 0,  1, 2, 3, 1 };
            float2x3 M23 = float2x3(1, 2, 3, 4, 5, 6);
            int Count = 2.9;
            int NegInt = -7;
            bool Flags[3] = { 1, 0, 2 };
            uint Mask = 0xFF | 0x100;
            float Half = (float)1 / 2;
            """
        )
    )
    d = {n: p.default for n, p in built.parameters.items()}
    np.testing.assert_allclose(d["Neg"], -2.5)
    np.testing.assert_allclose(d["Sum"], 5.0)
    np.testing.assert_allclose(d["TwoPi"], 2 * 3.14159265358979)
    np.testing.assert_allclose(d["Dir"], [0.5**0.5, 0.5**0.5, 0.0])
    np.testing.assert_allclose(d["Angle"], np.pi / 2)
    np.testing.assert_array_equal(d["Splat"], [0.5, 0.5, 0.5, 0.5])
    np.testing.assert_array_equal(d["Pairs"], [[1, 2], [3, 4], [-5, 6]])
    scale = d["Scale"]
    assert isinstance(scale, Value) and scale.shape == (4, 4) and scale.kind == FLOAT
    assert np.asarray(scale).dtype == np.float64  # the array the runtime makes of it
    np.testing.assert_array_equal(scale[3], [1, 2, 3, 1])  # row 3 = translation, row-major
    np.testing.assert_array_equal(d["M23"], [[1, 2, 3], [4, 5, 6]])
    np.testing.assert_array_equal(d["Count"], 2.0)
    np.testing.assert_array_equal(d["NegInt"], -7.0)
    np.testing.assert_array_equal(d["Flags"], [1.0, 0.0, 1.0])
    np.testing.assert_array_equal(d["Mask"], 0x1FF)
    np.testing.assert_array_equal(d["Half"], 0.5)
    assert built.statics["PI"].storage == ("static", "const")


def test_struct_defaults_are_dicts_by_field() -> None:
    built = clean(
        effect(
            """
            struct Light { float3 Dir; float4 Color; int On; };
            Light Sun = { 0, -1, 0, 1, 0.5, 0.25, 1, 3.7 };
            """
        )
    )
    sun = built.parameters["Sun"].default
    assert isinstance(sun, dict) and list(sun) == ["Dir", "Color", "On"]
    np.testing.assert_array_equal(sun["Dir"], [0, -1, 0])
    np.testing.assert_array_equal(sun["Color"], [1, 0.5, 0.25, 1])
    np.testing.assert_array_equal(sun["On"], 3.0)


def test_array_of_structs_default() -> None:
    built = clean(effect("struct P { float2 a; float b; };\nP Ps[2] = { {1, 2, 3}, {4, 5, 6} };"))
    ps = built.parameters["Ps"].default
    assert isinstance(ps, tuple) and len(ps) == 2
    np.testing.assert_array_equal(ps[1]["b"], 6.0)  # type: ignore[index,call-overload]


def test_a_default_that_is_not_constant_is_a_warning() -> None:
    # (A list with too few values, `float3 C = {1, 2};`, is already the checker's X3017.)
    built, sink = model(effect("float A; float B = A * 2;"))
    messages = [d.message for d in sink.items]
    assert messages[0] == "default of 'B' is not constant: 'A' is not a constant"
    assert built.parameters["B"].default is None


def test_storage_modifiers_semantic_and_register() -> None:
    built = clean(
        effect(
            """
            float4x4 WVP : WorldViewProjection;
            shared float Time : TIME;
            extern float Ext;
            const float Konst = 2;
            uniform float U;
            row_major float4x4 RM : register(c4);
            float4 PerStage : register(vs, c15) : register(ps, c0);
            cbuffer Frame { float4 Packed : packoffset(c1.y); };
            static float Hidden = 1;
            """
        )
    )
    p = built.parameters
    assert p["WVP"].semantic == "WORLDVIEWPROJECTION" and p["WVP"].storage == ("uniform",)
    assert p["Time"].storage == ("uniform", "shared") and p["Time"].semantic == "TIME"
    assert p["Ext"].storage == ("extern",)
    assert p["Konst"].storage == ("uniform", "const")
    assert p["U"].storage == ("uniform",)
    assert p["RM"].modifiers == ("row_major",) and p["RM"].register == "register(c4)"
    assert p["PerStage"].registers == ("register(vs, c15)", "register(ps, c0)")
    assert p["Packed"].register == "packoffset(c1.y)"
    assert "Hidden" not in p and built.statics["Hidden"].storage == ("static",)


def test_annotations_of_every_type_are_typed() -> None:
    built = clean(
        effect(
            """
            float Shininess <
                string UIName = "Shininess"; string UIWidget = "slider";
                float UIMin = 1; float UIMax = 128.0; int UISteps = 10; bool UIVisible = true;
                float3 UIColor = {1, 0.5, 0}; int2 Range = int2(-1, 3.9);
                float2x2 Basis = {1, 0, 0, 1}; half Half = -0.5;
            > = 32;
            """
        )
        .replace(
            "technique T {", 'technique T < string Script = "Technique=T;"; int Order = 2; > {'
        )
        .replace("pass P {", "pass P < bool Hidden = false; float Scale = 2; > {")
    )
    a = {n: (str(x.type), x.value) for n, x in built.parameters["Shininess"].annotations.items()}
    assert a == {
        "UIName": ("string", "Shininess"),
        "UIWidget": ("string", "slider"),
        "UIMin": ("float", 1.0),
        "UIMax": ("float", 128.0),
        "UISteps": ("int", 10),
        "UIVisible": ("bool", True),
        "UIColor": ("float3", (1.0, 0.5, 0.0)),
        "Range": ("int2", (-1, 3)),
        "Basis": ("float2x2", ((1.0, 0.0), (0.0, 1.0))),
        "Half": ("half", -0.5),
    }
    assert isinstance(a["UISteps"][1], int) and isinstance(a["UIVisible"][1], bool)
    technique = built.techniques[0]
    assert {n: x.value for n, x in technique.annotations.items()} == {
        "Script": "Technique=T;",
        "Order": 2,
    }
    assert {n: x.value for n, x in technique.passes[0].annotations.items()} == {
        "Hidden": False,
        "Scale": 2.0,
    }


def test_an_annotation_that_does_not_fit_its_type_is_a_warning_and_kept_as_text() -> None:
    built, sink = model(effect('float A < float UIMin = "low"; string S = 3; >;'))
    assert [d.message for d in sink.items] == [
        "annotation 'UIMin': a float annotation cannot hold a string",
        "annotation 'S': a string annotation needs a string literal",
    ]
    assert built.parameters["A"].annotations["UIMin"].value == '"low"'


def test_annotation_lines_as_tools_wrote_them() -> None:
    built = clean(
        effect(
            '#define SPACE "World"\n'
            'float3 L < string Space = (SPACE); string UIHelp = "first part " "second";\n'
            '           int width = 256, height = 1; String UIName = "Light"; >;'
        )
    )
    a = {n: (str(x.type), x.value) for n, x in built.parameters["L"].annotations.items()}
    assert a == {
        "Space": ("string", "World"),
        "UIHelp": ("string", "first part second"),
        "width": ("int", 256),
        "height": ("int", 1),
        "UIName": ("string", "Light"),
    }


def test_string_parameters_keep_their_semantic_value_and_annotations() -> None:
    built = clean(
        effect(
            'string Description = "A " "lit" " surface";\n'
            'string ModelFile : ModelData = "teapot.x";\n'
            'float Script : STANDARDSGLOBAL < string ScriptClass = "object";\n'
            '    string Script = "Technique=T;"; > = 0.8;'
        )
    )
    parameters = built.parameters
    assert parameters["Description"].default == "A lit surface"
    model_file = parameters["ModelFile"]
    assert (model_file.semantic, model_file.default) == ("MODELDATA", "teapot.x")
    script = parameters["Script"]
    assert script.semantic == "STANDARDSGLOBAL" and float(script.default) == 0.8
    assert script.annotations["Script"].value == "Technique=T;"


def test_annotations_and_string_parameters_change_nothing_in_the_glsl() -> None:
    # Same line for line, so #line directives agree: only the annotations and strings differ.
    plain = effect("float4 Tint = 1;\n\n")
    annotated = effect(
        'float4 Tint < string UIName = "Tint " "colour"; int w = 1, h = 2; > = 1;\n'
        'string Description : Notes = "annotated";\n'
    )
    texts = [
        t.replace(WHITE_PS, "float4 PS() : COLOR0 { return Tint; }") for t in (plain, annotated)
    ]
    first, second = (compile_effect(SourceFile("t.fx", t)).translation for t in texts)
    assert "uniform vec4 Tint;" in first.passes[0].fragment
    assert [(p.vertex, p.fragment) for p in first.passes] == [
        (p.vertex, p.fragment) for p in second.passes
    ]


def test_indexed_states_keep_their_index_and_the_element_they_name() -> None:
    globals_ = "float3 g_Light[2]; texture T; sampler S = sampler_state { Texture = <T>; };"
    states = (
        "LightPosition[0] = <g_Light[0]>; LightPosition[1] = (g_Light[1]); "
        "Texture[0] = <T>; Sampler[1] = (S); LightEnable[0] = true; ColorOp[0] = Modulate;"
    )
    built = clean(effect(globals_, states))
    p = built.techniques[0].passes[0]
    assert [(s.name, s.index, s.value) for s in p.states] == [
        ("LightPosition", 0, Reference("g_Light", "parameter", 0)),
        ("LightPosition", 1, Reference("g_Light", "parameter", 1)),
        ("Texture", 0, Reference("T", "texture")),
        ("Sampler", 1, Reference("S", "sampler")),
        ("LightEnable", 0, True),
        ("ColorOp", 0, "modulate"),
    ]
    assert str(p.states[0].value) == "<g_Light[0]>"
    sink = DiagnosticSink()
    resolve_pass_states(p, sink)
    notes = [d.message for d in sink.items if d.message.startswith("render state 'Sampler'")]
    assert notes and "sampler stage 1" in notes[0] and "register s1" in notes[0]


def test_compile_arguments_bind_uniform_parameters_to_effect_parameters() -> None:
    text = effect("float4x4 gWvp; float gScale = 2;").replace(
        "float4 VS(float4 p : POSITION0)",
        "float4 VS(float4 p : POSITION0, uniform float4x4 Wvp, uniform float k)",
    )
    built = clean(text.replace("compile vs_2_0 VS()", "compile vs_2_0 VS(gWvp, 3)"))
    vertex = built.techniques[0].passes[0].vertex
    assert vertex is not None
    wvp, k = vertex.args
    assert (wvp.parameter, wvp.value) == ("gWvp", None)  # read from the parameter when drawn
    assert (k.parameter, k.written, k.value.tolist()) == (None, 3, 3.0)  # type: ignore[union-attr]


def test_uniform_parameters_compile_leaves_out_take_their_default_or_zero() -> None:
    text = effect().replace(
        "float4 VS(float4 p : POSITION0)",
        "float4 VS(float4 p : POSITION0, uniform float k, uniform float2 o = float2(1, 2), "
        "uniform int n)",
    )
    built, sink = model(text.replace("compile vs_2_0 VS()", "compile vs_2_0 VS(3)"))
    vertex = built.techniques[0].passes[0].vertex
    assert vertex is not None
    values = [a.value.tolist() for a in vertex.args]  # type: ignore[union-attr]
    assert values == [3.0, [1.0, 2.0], 0.0]
    assert [a.text for a in vertex.args] == ["3", "float2(1, 2)", "0"]
    assert [d.message for d in sink.items] == [
        "uniform parameter 'n' of 'VS' gets no compile argument; it reads 0"
    ]


def test_compile_arguments_are_constants() -> None:
    text = effect().replace(
        "float4 VS(float4 p : POSITION0)",
        "float4 VS(float4 p : POSITION0, uniform float k, uniform float2 o)",
    )
    built = clean(text.replace("compile vs_2_0 VS()", "compile vs_2_0 VS(-2, float2(1, 0.5))"))
    vertex = built.techniques[0].passes[0].vertex
    assert vertex is not None
    k, o = vertex.args
    # Each value is shaped to its parameter's type; `written` keeps what the file says.
    assert (k.text, k.value.tolist(), k.written) == ("-2", -2.0, -2)  # type: ignore[union-attr]
    assert (o.text, o.value.tolist(), o.written) == ("float2(1, 0.5)", [1.0, 0.5], [1.0, 0.5])  # type: ignore[union-attr]


def test_compile_arguments_keep_the_kinds_written_and_take_the_parameters_type() -> None:
    text = effect("static const int LEVELS = 4;").replace(
        "float4 PS()", "float4 PS(uniform bool on, uniform float level, uniform int steps)"
    )
    built = clean(text.replace("compile ps_2_0 PS()", "compile ps_2_0 PS(true, 2, LEVELS * 2)"))
    pixel = built.techniques[0].passes[0].pixel
    assert pixel is not None
    on, level, steps = pixel.args
    assert (on.written, level.written, steps.written) == (True, 2, 8)
    assert [type(a.written) for a in pixel.args] == [bool, int, int]
    assert level.value.tolist() == 2.0 and steps.value.tolist() == 8.0  # type: ignore[union-attr]
    assert (steps.text, steps.constant) == ("LEVELS * 2", None)


def test_a_state_keeps_the_name_it_was_written_with() -> None:
    built = clean(
        effect(
            "texture2D Tex; sampler2D S = sampler_state "
            "{ Texture = <Tex>; MipLODBias = 0.5; minfilter = Point; MaxAnisotropy = 4; };",
            "zwriteenable = false; ZEnable = true;",
        )
    )
    fields = {f.name: f.written_name for f in built.samplers["S"].fields}
    assert fields == {
        "Texture": "",
        "MipMapLodBias": "MipLODBias",
        "MinFilter": "minfilter",
        "MaxAnisotropy": "",
    }
    assert built.samplers["S"].states["MipMapLodBias"] == 0.5
    states = {s.name: s.written_name for s in built.techniques[0].passes[0].states}
    assert states == {"ZWriteEnable": "zwriteenable", "ZEnable": ""}


def test_a_shader_state_that_is_not_compile_or_null_is_an_error() -> None:
    _, sink = model(effect("float4 Shader;", "PixelShader = (Shader);"))
    (error,) = sink.errors
    assert error.code is Code.UNSUPPORTED and "PixelShader = Shader" in error.message


# ---- the runtime reads the typed values ----------------------------------------------------


def test_runtime_pass_states_follow_the_typed_values() -> None:
    built = clean(
        effect(
            "",
            "CullMode = 1; ZEnable = false; ZWriteEnable = 0; ZFunc = 8; "
            "AlphaBlendEnable = TRUE; SrcBlend = SrcAlpha; DestBlend = 6; BlendOp = Max;",
        )
    )
    sink = DiagnosticSink()
    states = resolve_pass_states(built.techniques[0].passes[0], sink)
    assert sink.items == []
    assert states.cull is None and states.depth_test is False and states.depth_write is False
    assert states.depth_func == "1" and states.blend is True
    # Without SeparateAlphaBlendEnable, alpha blends like colour.
    assert states.blend_func == (0x0302, 0x0303, 0x0302, 0x0303)
    assert states.blend_op == (0x8008, 0x8008)


def test_runtime_reports_states_it_does_not_apply() -> None:
    built, _ = model(effect("float Bias;", "ShadeMode = Flat; Foo = 1; CullMode = (Bias);"))
    sink = DiagnosticSink()
    resolve_pass_states(built.techniques[0].passes[0], sink)
    assert [d.message for d in sink.items] == [
        "render state 'ShadeMode' is not applied yet",
        "render state 'CullMode' bound to 'Bias' is not applied yet",
    ]


# ---- D3D10 state objects -------------------------------------------------------------------


def test_d3d10_state_objects_are_typed_and_passes_reference_them() -> None:
    text = effect(
        """
        BlendState AlphaBlend {
            BlendEnable[0] = TRUE; SrcBlend = SRC_ALPHA; DestBlend = INV_SRC_ALPHA;
            RenderTargetWriteMask[0] = 0x0F;
        };
        DepthStencilState NoDepth { DepthEnable = FALSE; DepthWriteMask = ZERO; };
        RasterizerState NoCull { CullMode = NONE; FillMode = WIREFRAME; };
        """,
        "SetBlendState(AlphaBlend, float4(0, 0, 0, 0), 0xFFFFFFFF);\n"
        "SetDepthStencilState(NoDepth, 0); SetRasterizerState(NoCull);\n"
        "SetGeometryShader(NULL);",
    )
    built = clean(text)
    assert list(built.parameters) == [] and list(built.samplers) == []
    objects = {
        name: {f.name + ("" if f.index is None else f"[{f.index}]"): f.value for f in o.fields}
        for name, o in built.state_objects.items()
    }
    assert objects == {
        "AlphaBlend": {
            "BlendEnable[0]": True,
            "SrcBlend": "srcalpha",
            "DestBlend": "invsrcalpha",
            "RenderTargetWriteMask[0]": frozenset({"red", "green", "blue", "alpha"}),
        },
        "NoDepth": {"DepthEnable": False, "DepthWriteMask": "zero"},
        "NoCull": {"CullMode": "none", "FillMode": "wireframe"},
    }
    assert built.state_objects["NoCull"].kind == "RasterizerState"
    states = [(s.name, s.value) for s in built.techniques[0].passes[0].states]
    # The Set calls' extra arguments are the D3D9 states they stand for.
    assert states == [
        ("BlendState", Reference("AlphaBlend", "BlendState")),
        ("BlendFactor", Color(0.0, 0.0, 0.0, 0.0)),
        ("MultiSampleMask", 0xFFFFFFFF),
        ("DepthStencilState", Reference("NoDepth", "DepthStencilState")),
        ("StencilRef", 0),
        ("RasterizerState", Reference("NoCull", "RasterizerState")),
    ]


def test_d3d10_state_object_errors() -> None:
    _, sink = model(
        effect(
            "RasterizerState R { CullMode = CCW; Wobble = 1; };",
            "SetBlendState(R, float4(0, 0, 0, 0), 0xFFFFFFFF);\n"
            "SetGeometryShader(CompileShader(gs_4_0, VS()));",
        )
    )
    messages = [(d.severity, d.message) for d in sink.items]
    assert messages[0][0] is Severity.ERROR
    assert "RasterizerState state 'CullMode'" in messages[0][1]
    assert "None, Front or Back" in messages[0][1]
    assert messages[1] == (Severity.WARNING, "unknown RasterizerState state 'Wobble'")
    assert messages[2][0] is Severity.ERROR and "not a BlendState" in messages[2][1]
    assert messages[3] == (
        Severity.ERROR,
        "GeometryShader: only vertex and pixel shaders are supported",
    )


def test_shader_variables_are_resolved_for_passes_and_are_not_parameters() -> None:
    from fxcompat.compiler import compile_effect

    path = Path(__file__).parent / "corpus" / "technique" / "shader-variables.fx"
    model = compile_effect(path).model
    assert list(model.parameters) == ["WVP"]
    p0, p1 = model.techniques[0].passes
    assert p0.vertex.entry == "VS"  # type: ignore[union-attr]
    assert [a.written for a in p0.vertex.args] == [1.0]  # type: ignore[union-attr]
    assert p0.pixel.args != p1.pixel.args  # Shaders[1] and Shaders[0]  # type: ignore[union-attr]
