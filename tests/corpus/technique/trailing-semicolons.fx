// Semicolons after a technique and a pass block, which some exporters wrote.
float4x4 WorldViewProjection;

float4 SemiVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 SemiPS() : COLOR0 { return float4(0.2, 0.2, 0.2, 1.0); }

technique Semicolons
{
    pass P0
    {
        VertexShader = compile vs_2_0 SemiVS();
        PixelShader = compile ps_2_0 SemiPS();
    };
};
