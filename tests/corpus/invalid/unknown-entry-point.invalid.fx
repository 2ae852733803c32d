// The pass compiles 'MainPS', but the pixel shader is called 'ColorPS'.
float4x4 WorldViewProjection;

float4 MainVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ColorPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique Entry
{
    pass P0
    {
        VertexShader = compile vs_2_0 MainVS();
        PixelShader = compile ps_2_0 MainPS();
    }
}
