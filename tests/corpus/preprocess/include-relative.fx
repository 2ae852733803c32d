// A header in a subfolder, named relative to this file.
#include "lib/transform.fxh"

float4 Tint = float4(1.0, 0.8, 0.6, 1.0);

float4 TintPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return Tint * float4(texCoord, 0.0, 1.0);
}

technique Relative
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 TintPS();
    }
}
