// Functions with several return statements, and a void function returning early.
float4x4 WorldViewProjection;

float Band(float x)
{
    if (x < 0.33)
        return 0.0;
    if (x < 0.66)
        return 0.5;
    return 1.0;
}

void Clamp01(inout float3 color)
{
    if (all(color <= 1.0))
        return;
    color = saturate(color);
}

float4 ReturnVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ReturnPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float3 color = float3(Band(texCoord.x), Band(texCoord.y), 1.5);
    Clamp01(color);
    return float4(color, 1.0);
}

technique Returns
{
    pass P0
    {
        VertexShader = compile vs_3_0 ReturnVS();
        PixelShader = compile ps_3_0 ReturnPS();
    }
}
