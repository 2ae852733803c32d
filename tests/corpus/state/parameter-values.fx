// State values given by parameter expressions: a bool parameter and a comparison.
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

bool BlendOn = true;

technique FromParameters
{
    pass P0
    {
        AlphaBlendEnable = (BlendOn);
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
