"""D3D10-style effect syntax through the whole pipeline: Texture2D + SamplerState with
`.Sample()`, cbuffer members, switch, technique10 with SetVertexShader(CompileShader(...))."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

import fxcompat
from fxcompat.content import MeshData, TextureData
from fxcompat.runtime import render_effect

D3D10_FX = """\
cbuffer Parameters : register(b0)
{
    float4x4 WorldViewProjection;
    int Mode;
};
Texture2D Diffuse : register(t0);
SamplerState PointClamp { Filter = MIN_MAG_MIP_POINT; AddressU = CLAMP; AddressV = CLAMP; };

struct VSOut { float4 Position : SV_Position; float2 UV : TEXCOORD0; };

VSOut VS(float4 position : POSITION0, float2 uv : TEXCOORD0)
{
    VSOut o;
    o.Position = mul(position, WorldViewProjection);
    o.UV = uv;
    return o;
}

float4 PS(VSOut input) : SV_Target0
{
    float4 c = Diffuse.Sample(PointClamp, input.UV);
    switch (Mode)
    {
    case 1:
        c = c.bgra;
        break;
    case 2:
        c = Diffuse.SampleLevel(PointClamp, float2(0.9, 0.9), 0);
        break;
    default:
        break;
    }
    return c;
}

technique10 Textured
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, PS()));
    }
}
"""


@pytest.fixture()
def effect_path(tmp_path: Path) -> Path:
    path = tmp_path / "d3d10.fx"
    path.write_text(D3D10_FX)
    return path


def test_d3d10_effect_translates_to_a_combined_sampler(effect_path: Path) -> None:
    p = fxcompat.translate(effect_path).pass_("Textured", "P0")
    assert "uniform sampler2D fx_Diffuse_PointClamp;" in p.fragment
    assert "texture(fx_Diffuse_PointClamp, input_.UV)" in p.fragment
    assert "switch (Mode)" in p.fragment
    (binding,) = p.interface.samplers
    assert (binding.sampler, binding.texture) == ("PointClamp", "Diffuse")
    assert {u.name for u in p.interface.uniforms} == {"WorldViewProjection", "Mode"}


def quad() -> MeshData:
    positions = [(-1, -1, 0.5), (1, -1, 0.5), (1, 1, 0.5), (-1, 1, 0.5)]
    uvs = [(0, 1), (1, 1), (1, 0), (0, 0)]
    return MeshData(positions, [(3, 2, 1), (3, 1, 0)], uvs=uvs)


@pytest.mark.parametrize("mode, top_left", [(0, (255, 0, 0)), (1, (0, 0, 255)), (2, (0, 255, 0))])
def test_d3d10_effect_renders_with_its_sampler_state(
    ctx: Any, effect_path: Path, mode: int, top_left: tuple[int, int, int]
) -> None:
    texels = np.zeros((2, 2, 4), np.uint8)
    texels[0, 0] = (255, 0, 0, 255)  # top-left red
    texels[1, 1] = (0, 255, 0, 255)  # bottom-right green
    effect = fxcompat.load_effect(effect_path, ctx=ctx)
    effect.parameters["WorldViewProjection"].set_value(np.eye(4))
    effect.parameters["Mode"].set_value(mode)
    effect.parameters["Diffuse"].set_value(TextureData((texels,)))
    image = render_effect(effect, quad(), (8, 8))
    assert tuple(image[0, 0, :3]) == top_left
