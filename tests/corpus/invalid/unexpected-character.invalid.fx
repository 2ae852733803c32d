// A stray '$' where an operator was meant.
float4x4 WorldViewProjection;

float4 StrayVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection) $ 2.0;
}

float4 StrayPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique Stray
{
    pass P0
    {
        VertexShader = compile vs_2_0 StrayVS();
        PixelShader = compile ps_2_0 StrayPS();
    }
}
