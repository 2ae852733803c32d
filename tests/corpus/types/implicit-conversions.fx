// HLSL's implicit conversions: int to float, bool to float, scalar splat, truncation.
float4x4 WorldViewProjection;
float4x4 World;
int Levels = 3;
bool Inverted = false;

float4 ConvertVS(float4 position : POSITION0, float3 normal : NORMAL0,
                 out float3 outNormal : TEXCOORD0) : POSITION0
{
    float3x3 rotation = World;
    outNormal = mul(normal, rotation);
    return mul(position, WorldViewProjection);
}

float4 ConvertPS(float3 normal : TEXCOORD0) : COLOR0
{
    float levels = Levels;
    float invert = Inverted;
    float4 splat = 0.5;
    float3 truncated = splat;
    float lit = saturate(dot(normalize(normal), float3(0.0, 1.0, 0.0)));
    lit = floor(lit * levels) / levels;
    float2 pair = lit;
    return float4(abs(invert - truncated * lit), pair.y);
}

technique Conversions
{
    pass P0
    {
        VertexShader = compile vs_2_0 ConvertVS();
        PixelShader = compile ps_2_0 ConvertPS();
    }
}
