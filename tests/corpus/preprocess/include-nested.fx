// lib/outer.fxh includes "transform.fxh" and "color.fxh", which live next to it in lib/.
#include "lib/outer.fxh"

float GreyAmount = 0.5;

float4 GreyPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float3 color = float3(texCoord, 1.0 - texCoord.x);
    return float4(Desaturate(color, GreyAmount), 1.0);
}

technique Nested
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 GreyPS();
    }
}
