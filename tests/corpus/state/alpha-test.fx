// Alpha test (fixed function in D3D9, emulated in the fragment shader on GL).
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

technique AlphaTest
{
    pass Greater
    {
        AlphaTestEnable = true;
        AlphaFunc = Greater;
        AlphaRef = 128;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
    pass GreaterEqualHex
    {
        AlphaTestEnable = true;
        AlphaFunc = GreaterEqual;
        AlphaRef = 0x40;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
