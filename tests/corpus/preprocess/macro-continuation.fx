// A multi-line statement macro joined with backslashes, used inside a function.
#include "lib/transform.fxh"

float4 FogColor = float4(0.5, 0.6, 0.7, 1.0);
float FogStart = 0.2;
float FogEnd = 0.9;

#define APPLY_FOG(color, depth)                                       \
    {                                                                 \
        float fogAmount = saturate(((depth) - FogStart) /             \
                                   (FogEnd - FogStart));              \
        color.rgb = lerp(color.rgb, FogColor.rgb, fogAmount);         \
    }

float4 FoggedPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = float4(texCoord, 1.0, 1.0);
    APPLY_FOG(color, texCoord.y)
    return color;
}

technique Continuation
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 FoggedPS();
    }
}
