// Techniques declared through a TECHNIQUE macro, as MonoGame's stock effects do, with
// profile macros and a macro for the shared vertex-shader body.
#if OPENGL
    #define SV_POSITION POSITION
    #define VS_SHADERMODEL vs_3_0
    #define PS_SHADERMODEL ps_3_0
#else
    #define VS_SHADERMODEL vs_4_0_level_9_1
    #define PS_SHADERMODEL ps_4_0_level_9_1
#endif

#define TECHNIQUE(name, vsname, psname) \
    technique name { pass { VertexShader = compile VS_SHADERMODEL vsname(); PixelShader = compile PS_SHADERMODEL psname(); } }

float4x4 WorldViewProjection;
float4 DiffuseColor = float4(1.0, 1.0, 1.0, 1.0);

struct VSOutput
{
    float4 Position : SV_POSITION;
    float4 Color : COLOR0;
};

VSOutput PlainVS(float4 position : POSITION0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.Color = DiffuseColor;
    return output;
}

VSOutput VertexColorVS(float4 position : POSITION0, float4 color : COLOR0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.Color = DiffuseColor * color;
    return output;
}

float4 ColorPS(VSOutput input) : COLOR0
{
    return input.Color;
}

TECHNIQUE(Plain, PlainVS, ColorPS);
TECHNIQUE(VertexColor, VertexColorVS, ColorPS);
