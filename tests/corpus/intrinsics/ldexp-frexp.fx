// ldexp and frexp splitting and rebuilding a value.
float4x4 WorldViewProjection;

float4 LdexpVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 LdexpPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float value = texCoord.x * 100.0 + 1.0;
    float exponent;
    float mantissa = frexp(value, exponent);
    float rebuilt = ldexp(mantissa, exponent);
    return float4(mantissa, exponent / 8.0, rebuilt / 101.0, 1.0);
}

technique Ldexp
{
    pass P0
    {
        VertexShader = compile vs_3_0 LdexpVS();
        PixelShader = compile ps_3_0 LdexpPS();
    }
}
