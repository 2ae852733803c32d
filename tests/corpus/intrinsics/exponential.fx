// exp, exp2, log, log2, log10, pow, sqrt and rsqrt.
float4x4 WorldViewProjection;
float Exposure = 1.0;

float4 ExpVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ExpPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float x = texCoord.x + 0.01;
    float a = exp(-x * Exposure);
    float b = exp2(x) * 0.5;
    float c = log(1.0 + x) + log2(1.0 + x) + log10(1.0 + x);
    float d = pow(x, 2.2);
    float e = sqrt(x) * rsqrt(x + 1.0);
    return float4(a, b * c, d + e, 1.0);
}

technique Exponential
{
    pass P0
    {
        VertexShader = compile vs_2_0 ExpVS();
        PixelShader = compile ps_2_0 ExpPS();
    }
}
