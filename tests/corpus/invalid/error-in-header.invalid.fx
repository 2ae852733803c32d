// The mistake is in an included header; the message must name the header and its line.
#include "lib/broken.fxh"

float4x4 WorldViewProjection;

float4 HeaderVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 HeaderPS() : COLOR0
{
    return Shade(float3(0.0, 1.0, 0.0));
}

technique Header
{
    pass P0
    {
        VertexShader = compile vs_2_0 HeaderVS();
        PixelShader = compile ps_2_0 HeaderPS();
    }
}
