// technique10 and technique11 blocks with SM4 profiles.
float4x4 WorldViewProjection;

float4 ModernVS(float4 position : POSITION0) : SV_Position
{
    return mul(position, WorldViewProjection);
}

float4 ModernPS() : SV_Target
{
    return float4(0.1, 0.8, 0.3, 1.0);
}

technique10 Ten
{
    pass P0
    {
        VertexShader = compile vs_4_0 ModernVS();
        PixelShader = compile ps_4_0 ModernPS();
    }
}

technique11 Eleven
{
    pass P0
    {
        VertexShader = compile vs_5_0 ModernVS();
        PixelShader = compile ps_5_0 ModernPS();
    }
}
