"""Conformance harness: evaluate an HLSL expression on the GPU, through fxcompat's translation
and runtime, for a grid of inputs, into an RGBA32F target.

Each sample is one point primitive at its own pixel, carrying its inputs `a`, `b`, `c` (float4)
as vertex attributes. A point's varyings are not interpolated, so both stages see the inputs
exactly as uploaded: the vertex-stage variant evaluates in the vertex shader and passes the
result on, the pixel-stage variant evaluates in the pixel shader. The float target keeps the
results unclamped and unrounded, so tests can compare them with numpy's evaluation of HLSL's
definition within a stated tolerance.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.compiler import compile_effect
from fxcompat.runtime.effect import Effect
from fxcompat.runtime.render import RenderTarget
from fxcompat.runtime.states import restore_default_states
from fxcompat.source import SourceFile

SIDE = 8  # samples per side: 64 per case
MISSING = -7777.0  # what the target is cleared to: a pixel still holding it was never drawn

# Results of any numeric shape up to 4 components come back as a float4 (HLSL picks the exact
# overload; bools become 0/1, ints their value).
_PACK = "\n".join(
    f"float4 pack({t}{n if n > 1 else ''} x) {{ return float4(x{', 0' * (4 - n)}); }}"
    for t in ("float", "int", "bool")
    for n in (1, 2, 3, 4)
).replace("float4(x)", "(float4)x")

_EFFECT = """\
{pack}
{helpers}
struct VSIn
{{
    float4 Position : POSITION0;
    float4 A : TEXCOORD0;
    float4 B : TEXCOORD1;
    float4 C : TEXCOORD2;
}};
struct VSOut
{{
    float4 Position : POSITION0;
    float4 A : TEXCOORD0;
    float4 B : TEXCOORD1;
    float4 C : TEXCOORD2;
    float4 R : TEXCOORD3;
}};
float4 Eval(float4 a, float4 b, float4 c)
{{
{body}
}}
VSOut VS(VSIn input)
{{
    VSOut output;
    output.Position = input.Position;
    output.A = input.A;
    output.B = input.B;
    output.C = input.C;
    output.R = {vertex_result};
    return output;
}}
float4 PS(VSOut input) : COLOR0
{{
    return {pixel_result};
}}
technique Conformance
{{
    pass P0
    {{
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 PS();
    }}
}}
"""

STAGES = ("pixel", "vertex")


@dataclass(frozen=True)
class Inputs:
    # One row per sample: the float4 inputs `a`, `b`, `c` as float32 (what the GPU gets).
    a: npt.NDArray[np.float32]
    b: npt.NDArray[np.float32]
    c: npt.NDArray[np.float32]


def random_inputs(seed: int, low: float, high: float, specials: tuple[float, ...] = ()) -> Inputs:
    """SIDE² samples uniform in [low, high); `specials` (0, NaN, ...) fill the first rows."""
    rng = np.random.default_rng(seed)
    a, b, c = (rng.uniform(low, high, (SIDE * SIDE, 4)).astype(np.float32) for _ in range(3))
    for row, value in enumerate(specials):
        a[row, :] = value
    return Inputs(a, b, c)


def effect_text(body: str, stage: str, helpers: str = "") -> str:
    """The effect whose `stage` evaluates `body` (statements ending in `return pack(...)`)."""
    evaluated = "Eval(input.A, input.B, input.C)"
    return _EFFECT.format(
        pack=_PACK,
        helpers=helpers,
        body=body,
        vertex_result=evaluated if stage == "vertex" else "0",
        pixel_result=evaluated if stage == "pixel" else "input.R",
    )


def evaluate(
    ctx: Any,
    body: str,
    stage: str,
    inputs: Inputs,
    helpers: str = "",
    values: dict[str, Any] | None = None,
) -> Any:
    """Render the case; returns (samples, 4) float32 results, row i for input row i.
    `values` sets parameters that `helpers` declares (numbers, arrays, structs, textures)."""
    source = SourceFile("conformance.fx", effect_text(body, stage, helpers))
    pixels = draw(ctx, source, _point_channels(inputs), ctx.POINTS, values=values)
    results = pixels.reshape(SIDE * SIDE, 4)
    assert not np.any(results == MISSING), "a sample's point was not drawn"
    return results


def _point_channels(inputs: Inputs) -> dict[str, Any]:
    """One point per sample, at the centre of its pixel (row 0 = top), carrying a, b, c."""
    index = np.arange(SIDE * SIDE)
    x = (index % SIDE + 0.5) / SIDE * 2 - 1
    y = 1 - (index // SIDE + 0.5) / SIDE * 2  # D3D clip space: +y is the top row
    position = np.stack([x, y, np.zeros_like(x), np.ones_like(x)], axis=1)
    return {
        "POSITION0": position,
        "TEXCOORD0": inputs.a,
        "TEXCOORD1": inputs.b,
        "TEXCOORD2": inputs.c,
    }


def draw(
    ctx: Any,
    source: SourceFile,
    channels: dict[str, Any],
    primitive: int,
    half_pixel_offset: bool = False,
    values: dict[str, Any] | None = None,
) -> Any:
    """Compile `source`, draw `channels` (float4 vertex data by semantic) as `primitive` with
    its first pass into a SIDE x SIDE RGBA32F target cleared to MISSING; (SIDE, SIDE, 4)."""
    compiled = compile_effect(source, half_pixel_offset=half_pixel_offset)
    effect = Effect(compiled, ctx)
    for name, value in (values or {}).items():
        effect.parameters[name].set_value(value)
    effect_pass = effect.current_technique.passes[0]
    program = effect_pass.program
    target = RenderTarget(ctx, (SIDE, SIDE), float32=True)
    buffers = []
    try:
        target.clear((MISSING,) * 4)
        ctx.viewport = (0, 0, SIDE, SIDE)
        effect_pass.apply()
        content = []
        for attribute in effect_pass.glsl.interface.attributes:
            if attribute.name not in program:
                continue  # the driver optimized an unused input away
            data = np.ascontiguousarray(channels[attribute.semantic], dtype="f4")
            buffers.append(ctx.buffer(data.tobytes()))
            content.append((buffers[-1], "4f", attribute.name))
        vao = ctx.vertex_array(program, content)
        vao.render(primitive)
        vao.release()
        restore_default_states(ctx)
        return target.read()
    finally:
        for buffer in buffers:
            buffer.release()
        target.release()


_QUAD_EFFECT = """\
{helpers}
struct VSOut
{{
    float4 Position : POSITION0;
    float4 P : TEXCOORD0;
}};
VSOut VS(float4 position : POSITION0, float4 p : TEXCOORD0)
{{
    VSOut output;
    output.Position = position;
    output.P = p;
    return output;
}}
float4 PS(VSOut input, float2 vpos : VPOS, float face : VFACE) : COLOR0
{{
    return {result};
}}
technique Quad
{{
    pass P0
    {{
        CullMode = None;
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 PS();
    }}
}}
"""


def evaluate_quad(
    ctx: Any,
    result: str,
    clockwise: bool = True,
    half_pixel_offset: bool = False,
    helpers: str = "",
    values: dict[str, Any] | None = None,
) -> Any:
    """Render a full-screen quad whose pixel shader returns `result` (HLSL, float4), given
    `input.P` = the D3D pixel coordinates (x right, y down) interpolated, `vpos` and `face`.
    `clockwise`: D3D's front-facing winding, else the back face is drawn. `helpers` and
    `values` as for `evaluate`. (SIDE, SIDE, 4)."""
    source = SourceFile("quad.fx", _QUAD_EFFECT.format(result=result, helpers=helpers))
    # Corners in D3D clip space (+y up) and the pixel coordinates there (+y down).
    corners = np.array([[-1, 1], [1, 1], [1, -1], [-1, -1]], dtype=np.float64)
    position = np.column_stack([corners, np.zeros(4), np.ones(4)])
    pixel = np.column_stack([(corners[:, 0] + 1) / 2 * SIDE, (1 - corners[:, 1]) / 2 * SIDE])
    coordinates = np.column_stack([pixel, np.zeros((4, 2))])
    order = [0, 1, 2, 0, 2, 3] if clockwise else [0, 2, 1, 0, 3, 2]
    channels = {"POSITION0": position[order], "TEXCOORD0": coordinates[order]}
    return draw(ctx, source, channels, ctx.TRIANGLES, half_pixel_offset, values)
