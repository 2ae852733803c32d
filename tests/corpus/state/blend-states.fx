// Blend states: alpha blending, separate alpha blending, blend ops and a blend factor.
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

technique Blending
{
    pass Alpha
    {
        AlphaBlendEnable = true;
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
        BlendOp = Add;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass SeparateAlpha
    {
        AlphaBlendEnable = true;
        SeparateAlphaBlendEnable = true;
        SrcBlend = One;
        DestBlend = InvSrcAlpha;
        SrcBlendAlpha = Zero;
        DestBlendAlpha = One;
        BlendOpAlpha = Max;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Factor
    {
        AlphaBlendEnable = true;
        SrcBlend = BlendFactor;
        DestBlend = InvBlendFactor;
        BlendOp = RevSubtract;
        BlendFactor = 0x80808080;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass Other
    {
        AlphaBlendEnable = true;
        SrcBlend = DestColor;
        DestBlend = SrcColor;
        BlendOp = Min;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
