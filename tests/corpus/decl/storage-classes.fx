// Every storage class a global can carry, alone and combined.
uniform float4x4 WorldViewProjection;
extern float Brightness = 1.0;
shared float Time;
static float Phase = 0.25;
const float Contrast = 1.2;
static const float3 LumaWeights = float3(0.299, 0.587, 0.114);
uniform const float Gamma = 2.2;

float4 StorageVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 StoragePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float wave = 0.5 + 0.5 * sin(Time + Phase);
    float3 color = float3(texCoord, wave) * Brightness;
    float luma = dot(color, LumaWeights);
    color = lerp(luma.xxx, color, Contrast);
    return float4(pow(saturate(color), 1.0 / Gamma), 1.0);
}

technique Storage
{
    pass P0
    {
        VertexShader = compile vs_2_0 StorageVS();
        PixelShader = compile ps_2_0 StoragePS();
    }
}
