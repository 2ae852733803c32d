// Rasterizer states: every cull mode and fill mode, scissor and multisampling.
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

technique Raster
{
    pass Front
    {
        CullMode = CCW;
        FillMode = Solid;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Back
    {
        CullMode = CW;
        FillMode = WireFrame;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Both
    {
        CullMode = None;
        FillMode = Point;
        ScissorTestEnable = true;
        MultiSampleAntialias = false;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
