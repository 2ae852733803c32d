// Object-like macros as constants, an array size and a loop bound.
#define PI 3.14159265
#define TAP_COUNT 4
#define TAP_SPACING (1.0 / 256.0)

#include "lib/transform.fxh"

texture2D Source;
sampler2D SourceSampler = sampler_state
{
    Texture = <Source>;
};

float Weights[TAP_COUNT] = { 0.4, 0.3, 0.2, 0.1 };

float4 BlurPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    for (int i = 0; i < TAP_COUNT; i++)
    {
        float2 offset = float2(i * TAP_SPACING, 0.0);
        sum += tex2D(SourceSampler, texCoord + offset) * Weights[i];
    }
    return sum * (0.5 + 0.5 * cos(PI * texCoord.y));
}

technique Blur
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 BlurPS();
    }
}
