// 'Sideways' is not a CullMode; the values are None, CW and CCW.
float4x4 WorldViewProjection;

float4 StateVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 StatePS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique BadState
{
    pass P0
    {
        CullMode = Sideways;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
