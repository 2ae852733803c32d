// lib/once.fxh has '#pragma once'; the second include must add nothing.
#include "lib/transform.fxh"
#include "lib/once.fxh"
#include "lib/once.fxh"

float4 OncePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return Brighten(float4(texCoord, 0.25, 1.0));
}

technique Once
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 OncePS();
    }
}
