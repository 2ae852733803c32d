// Render states written before, between and after the shader assignments.
float4x4 WorldViewProjection;

float4 OrderVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 OrderPS() : COLOR0 { return float4(1.0, 1.0, 1.0, 0.5); }

technique Order
{
    pass P0
    {
        CullMode = None;
        VertexShader = compile vs_2_0 OrderVS();
        AlphaBlendEnable = true;
        PixelShader = compile ps_2_0 OrderPS();
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
    }
}
