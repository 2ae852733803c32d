// frac, fmod with negative operands, floor, ceil, round, trunc, abs, sign and modf.
float4x4 WorldViewProjection;

float4 RoundVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 RoundPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float2 x = texCoord * 7.0 - 3.5;
    float2 f = frac(x);
    float2 m = fmod(x, 1.5);
    float2 fl = floor(x);
    float2 ce = ceil(x);
    float2 ro = round(x);
    float2 tr = trunc(x);
    float2 ab = abs(x);
    float2 sg = sign(x);
    float2 whole;
    float2 part = modf(x, whole);
    float2 sum = f + m + fl + ce + ro + tr + ab + sg + part + whole;
    return float4(frac(sum * 0.1), 0.0, 1.0);
}

technique Rounding
{
    pass P0
    {
        VertexShader = compile vs_3_0 RoundVS();
        PixelShader = compile ps_3_0 RoundPS();
    }
}
