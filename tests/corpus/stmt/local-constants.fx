// const and static const locals, including a constant lookup table.
float4x4 WorldViewProjection;

float4 ConstVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ConstPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    const float gamma = 2.2;
    static const float3 ramp[3] = { { 0.1, 0.1, 0.3 }, { 0.8, 0.4, 0.1 }, { 1.0, 1.0, 0.9 } };
    const int index = (int)(saturate(texCoord.x) * 2.0);
    float3 color = ramp[index];
    return float4(pow(color, 1.0 / gamma), 1.0);
}

technique Constants
{
    pass P0
    {
        VertexShader = compile vs_3_0 ConstVS();
        PixelShader = compile ps_3_0 ConstPS();
    }
}
