// 'break' outside any loop or switch.
float4x4 WorldViewProjection;

float4 BreakVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 BreakPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    if (texCoord.x > 0.5)
        break;
    return float4(texCoord, 0.0, 1.0);
}

technique Break
{
    pass P0
    {
        VertexShader = compile vs_2_0 BreakVS();
        PixelShader = compile ps_2_0 BreakPS();
    }
}
