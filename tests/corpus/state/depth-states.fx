// Depth states: test on/off, write mask, comparison function and depth bias.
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

technique Depth
{
    pass Decal
    {
        ZEnable = true;
        ZWriteEnable = false;
        ZFunc = LessEqual;
        DepthBias = -0.0001;
        SlopeScaleDepthBias = -1.0;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Overlay
    {
        ZEnable = false;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Reverse
    {
        ZEnable = true;
        ZFunc = GreaterEqual;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
