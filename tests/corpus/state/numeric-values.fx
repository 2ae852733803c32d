// Numeric spellings of state values: 0/1 for booleans, D3D enum numbers, hex masks.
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

technique Numeric
{
    pass P0
    {
        ZEnable = 1;
        ZWriteEnable = 0;
        AlphaBlendEnable = 1;
        SrcBlend = 5;
        DestBlend = 6;
        CullMode = 1;
        StencilMask = 0xFFFFFFFF;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
