// The declaration on line 2 lacks its ';', so the error is reported at line 3's first token.
float4x4 WorldViewProjection
float4 Tint = float4(1.0, 1.0, 1.0, 1.0);

float4 TintVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 TintPS() : COLOR0
{
    return Tint;
}

technique Broken
{
    pass P0
    {
        VertexShader = compile vs_2_0 TintVS();
        PixelShader = compile ps_2_0 TintPS();
    }
}
