// A technique and passes without names.
float4x4 WorldViewProjection;

float4 NamelessVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 NamelessPS() : COLOR0 { return float4(0.5, 0.5, 0.5, 1.0); }

technique
{
    pass
    {
        VertexShader = compile vs_2_0 NamelessVS();
        PixelShader = compile ps_2_0 NamelessPS();
    }
    pass
    {
        AlphaBlendEnable = true;
        VertexShader = compile vs_2_0 NamelessVS();
        PixelShader = compile ps_2_0 NamelessPS();
    }
}
