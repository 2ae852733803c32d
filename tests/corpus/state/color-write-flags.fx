// ColorWriteEnable as a flag set, a single flag, zero, and per render target.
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

technique ColorWrites
{
    pass RedGreen
    {
        ColorWriteEnable = Red | Green;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass AllButAlpha
    {
        ColorWriteEnable = RED | GREEN | BLUE;
        ColorWriteEnable1 = Alpha;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Nothing
    {
        ColorWriteEnable = 0;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Everything
    {
        ColorWriteEnable = 0x0F;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
