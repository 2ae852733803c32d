// Shared by the preprocess cases: one transform and the vertex shader that uses it.
#ifndef LIB_TRANSFORM_FXH
#define LIB_TRANSFORM_FXH

float4x4 WorldViewProjection;

struct VSInput
{
    float4 Position : POSITION0;
    float2 TexCoord : TEXCOORD0;
};

struct VSOutput
{
    float4 Position : POSITION0;
    float2 TexCoord : TEXCOORD0;
};

VSOutput TransformVS(VSInput input)
{
    VSOutput output;
    output.Position = mul(input.Position, WorldViewProjection);
    output.TexCoord = input.TexCoord;
    return output;
}

#endif // LIB_TRANSFORM_FXH
