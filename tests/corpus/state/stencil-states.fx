// Stencil states: a mask-writing pass, a masked pass and two-sided stencil.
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

technique Stencil
{
    pass Write
    {
        StencilEnable = true;
        StencilFunc = Always;
        StencilRef = 1;
        StencilMask = 0xFF;
        StencilWriteMask = 0xFF;
        StencilPass = Replace;
        StencilFail = Keep;
        StencilZFail = Keep;
        ColorWriteEnable = 0;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Test
    {
        StencilEnable = true;
        StencilFunc = Equal;
        StencilRef = 1;
        StencilPass = Keep;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass ShadowVolume
    {
        StencilEnable = true;
        TwoSidedStencilMode = true;
        CullMode = None;
        StencilFunc = Always;
        StencilZFail = Incr;
        CCW_StencilFunc = Always;
        CCW_StencilZFail = Decr;
        CCW_StencilPass = Keep;
        CCW_StencilFail = Keep;
        ZWriteEnable = false;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Operations
    {
        StencilEnable = true;
        StencilFunc = NotEqual;
        StencilPass = IncrSat;
        StencilFail = DecrSat;
        StencilZFail = Invert;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
