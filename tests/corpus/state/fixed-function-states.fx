// Fixed-function and miscellaneous states that XNA-era effects still set.
float4x4 WorldViewProjection;
float4 Color = float4(1.0, 0.5, 0.25, 0.5);

float4 StateVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 StatePS() : COLOR0
{
    return Color;
}

technique Legacy
{
    pass P0
    {
        Lighting = false;
        FogEnable = false;
        SRGBWriteEnable = false;
        PointSize = 4.0;
        DitherEnable = true;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
