// A statement inside a function body without its ';'.
float4x4 WorldViewProjection;

float4 BodyVS(float4 position : POSITION0) : POSITION0
{
    float4 p = mul(position, WorldViewProjection)
    return p;
}

float4 BodyPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique Broken
{
    pass P0
    {
        VertexShader = compile vs_2_0 BodyVS();
        PixelShader = compile ps_2_0 BodyPS();
    }
}
