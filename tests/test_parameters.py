"""Effect parameters of every type reach the shaders: scalars (bool, int, float), vectors,
matrices in XNA memory order, arrays (of vectors, matrices, bools), structs with array
members, arrays of structs. Each case sets values through `parameters[...].set_value`, draws,
and reads the RGBA32F result back; defaults from initializers hold until set."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import pytest

from fxcompat.compiler import compile_effect
from fxcompat.content import MeshData
from fxcompat.diagnostics import FxError
from fxcompat.reference import render_reference
from fxcompat.runtime.effect import Effect
from fxcompat.runtime.render import RenderTarget
from fxcompat.runtime.states import restore_default_states
from fxcompat.runtime.values import float32_bytes
from fxcompat.source import SourceFile
from tests.conformance import effect_text, evaluate, random_inputs

DECLARATIONS = """
struct Light { float3 Direction; float4 Color; float Power[2]; };
Light Sun = { float3(0, -1, 0), float4(1, 0.5, 0.25, 1), { 2, 3 } };
Light Lamps[2];
float4 Tints[3] = { float4(1, 0, 0, 1), float4(0, 1, 0, 1), float4(0, 0, 1, 1) };
float4x4 Bones[2];
float3x2 Skew;
int Mode = 2;
bool Flags[2] = { true, false };
float Scale = 0.5;
"""
INPUTS = random_inputs(1, -1.0, 1.0)


def read(ctx: Any, expression: str, values: dict[str, Any] | None = None) -> Any:
    """`expression` (HLSL, float4) evaluated at every sample; the first sample's result."""
    body = f"    return {expression};"
    got = evaluate(ctx, body, "pixel", INPUTS, DECLARATIONS, values)
    assert np.all(got == got[0])  # no per-sample input is read
    return got[0]


def test_defaults_from_initializers_hold_until_set(ctx: Any) -> None:
    np.testing.assert_allclose(read(ctx, "Sun.Color * Sun.Power[1]"), [3, 1.5, 0.75, 3])
    np.testing.assert_allclose(read(ctx, "Tints[2] * Mode + (Flags[0] ? 1 : 0)"), [1, 1, 3, 3])
    np.testing.assert_allclose(read(ctx, "float4(Scale, Flags[1], 0, 0)"), [0.5, 0, 0, 0])


def test_struct_fields_are_set_by_mapping_and_others_keep_their_values(ctx: Any) -> None:
    values = {"Sun": {"Power": [5, 7]}}
    np.testing.assert_allclose(read(ctx, "Sun.Color * Sun.Power[1]", values), [7, 3.5, 1.75, 7])
    np.testing.assert_allclose(
        read(ctx, "float4(Sun.Direction, Sun.Power[0])", values), [0, -1, 0, 5]
    )


def test_arrays_of_structs(ctx: Any) -> None:
    lamps = [
        {"Color": [1, 2, 3, 4], "Power": [1, 10]},
        {"Color": [5, 6, 7, 8], "Direction": [1, 1, 1], "Power": [100, 1000]},
    ]
    got = read(ctx, "Lamps[1].Color * Lamps[0].Power[1] + Lamps[1].Power[0]", {"Lamps": lamps})
    np.testing.assert_allclose(got, [150, 160, 170, 180])
    np.testing.assert_allclose(
        read(ctx, "float4(Lamps[1].Direction, 0)", {"Lamps": lamps}), [1, 1, 1, 0]
    )


def test_matrix_arrays_and_non_square_matrices_in_xna_order(ctx: Any) -> None:
    rng = np.random.default_rng(3)
    bones = rng.uniform(-1, 1, (2, 4, 4))
    skew = rng.uniform(-1, 1, (3, 2))
    values = {"Bones": bones, "Skew": skew}
    v = np.array([0.5, -1.0, 2.0, 1.0])
    got = read(ctx, "mul(float4(0.5, -1, 2, 1), Bones[1])", values)
    np.testing.assert_allclose(got, v @ bones[1], rtol=1e-5, atol=1e-6)
    got = read(ctx, "float4(mul(float3(1, 2, 3), Skew), Skew._m21, Skew[1][0])", values)
    np.testing.assert_allclose(
        got, [*(np.array([1, 2, 3]) @ skew), skew[2, 1], skew[1, 0]], rtol=1e-5
    )


def test_ints_and_bools(ctx: Any) -> None:
    values = {"Mode": 7, "Flags": [False, True]}
    np.testing.assert_allclose(
        read(ctx, "float4(Mode, Flags[0], Flags[1], Mode / 2)", values), [7, 0, 1, 3]
    )


def test_floats_reach_the_shader_as_float32_does(ctx: Any) -> None:
    # A uniform is float32, as on the GPU: beyond its range a value is infinite, at its edge
    # it rounds to the largest float32, and no Python warning says anything about it.
    largest = float(np.finfo(np.float32).max)
    values = {"Scale": 1e39, "Tints": [[largest, -1e39, 1e-46, 0.1]] * 3}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = read(ctx, "float4(Scale, -Scale, 0, 0)", values)
        tint = read(ctx, "Tints[1]", values)
    assert got[0] == np.inf and got[1] == -np.inf
    assert tint.tolist() == [largest, -np.inf, 0.0, float(np.float32(0.1))]


@pytest.mark.parametrize("count", [1, 16, 64, 65, 300])
def test_float_uniform_bytes_are_numpys_float32(count: int) -> None:
    # Small values are packed by struct, large ones by numpy: the bytes are numpy's either way.
    rng = np.random.default_rng(count)
    values = rng.normal(size=count) * 10.0 ** rng.uniform(-50, 40, count)
    specials = [np.nan, np.inf, -1e39, 3.4028236e38, -0.0, 5e-324]  # 3.4028236e38 is inf
    spread = values[::7][: len(specials)]
    spread[:] = specials[: len(spread)]
    backwards = values[::-1]  # not contiguous
    with np.errstate(over="ignore"):
        expected = values.astype(np.float32).tobytes(), backwards.astype(np.float32).tobytes()
    assert (float32_bytes(values), float32_bytes(backwards)) == expected


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("Sun", [1, 2, 3], "'Sun' is a struct Light: give a mapping of its fields"),
        (
            "Sun",
            {"Colour": [1, 1, 1, 1]},
            r"struct Light has no field 'Colour' \(it has: Direction, Color, Power\)",
        ),
        (
            "Sun",
            {"Power": [1, 2, 3]},
            r"'Sun.Power' is a float\[2\]: expected shape \(2,\), got \(3,\)",
        ),
        ("Lamps", [{}], r"'Lamps' is a Light\[2\]: give 2 values, not 1"),
        ("Lamps", [{}, {"Color": "red"}], "'Lamps\\[1\\].Color' expects a float4 value"),
        ("Bones", np.eye(4), r"'Bones' is a float4x4\[2\]: expected shape \(2, 4, 4\)"),
        ("Nope", 1, "the effect has no parameter 'Nope'"),
    ],
)
def test_a_wrong_value_names_the_parameter_and_the_type(
    ctx: Any, name: str, value: Any, message: str
) -> None:
    text = effect_text("    return Sun.Color;", "pixel", DECLARATIONS)
    effect = Effect(compile_effect(SourceFile("p.fx", text)), ctx)
    before = {p.name: p.version for p in effect.parameters}
    with pytest.raises(FxError, match=message):
        effect.parameters[name].set_value(value)
    assert {p.name: p.version for p in effect.parameters} == before  # nothing half set


# ---- parameters the shaders assign to (fxc's backwards-compatibility mode, /Gec)

SIZE = 16

ASSIGNED = """
float Scale = 1;
float4 Tint;
struct VSOut { float4 Position : POSITION0; float4 Color : COLOR0; };
void Brighten() { Tint.rgb = Tint.rgb * 2; }
VSOut VS(float4 position : POSITION0)
{
    VSOut output;
    Scale = Scale * 0.5;
    Brighten();
    output.Position = float4(position.xy * Scale, 0, 1);
    output.Color = Tint;
    return output;
}
float4 PS(float4 color : COLOR0) : COLOR0
{
    return color - Tint * 0.5 + float4(0, 0, 0, Scale);
}
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""


def test_a_parameter_a_shader_assigns_to_is_that_shaders_own_copy(ctx: Any) -> None:
    # The vertex shader halves Scale (the quad covers the middle half of the target) and its
    # helper doubles Tint.rgb; the pixel shader still reads the values set on the effect.
    compiled = compile_effect(SourceFile("assigned.fx", ASSIGNED))
    assert {w.message.split("'")[1] for w in compiled.warnings} == {"Scale", "Tint"}
    effect = Effect(compiled, ctx)
    tint = np.array([0.2, 0.1, 0.3, 0.4])
    effect.parameters["Tint"].set_value(tint)
    quad = MeshData([(-1, 1, 0), (1, 1, 0), (1, -1, 0), (-1, -1, 0)], [(0, 1, 2), (0, 2, 3)])
    expected = np.zeros((SIZE, SIZE, 4))
    quarter = SIZE // 4
    expected[quarter:-quarter, quarter:-quarter] = np.append(tint[:3] * 1.5, tint[3] * 0.5 + 1)
    for image in (_gl_image(ctx, effect, quad), render_reference(effect, quad, (SIZE, SIZE))):
        np.testing.assert_allclose(image, expected, atol=1e-6)
    assert effect.parameters["Scale"].value == 1  # the effect's value is untouched


def _gl_image(ctx: Any, effect: Effect, mesh: MeshData) -> Any:
    target = RenderTarget(ctx, (SIZE, SIZE), float32=True)
    try:
        target.clear((0.0, 0.0, 0.0, 0.0))
        ctx.viewport = (0, 0, SIZE, SIZE)
        for effect_pass in effect.current_technique.passes:
            effect_pass.apply()
            effect_pass.draw(mesh)
            restore_default_states(ctx)
        return target.read().astype(np.float64)
    finally:
        target.release()
