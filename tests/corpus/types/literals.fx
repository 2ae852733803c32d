// Numeric literal spellings: suffixes, exponents, leading and trailing points, hex.
float4x4 WorldViewProjection;

float4 LiteralVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 LiteralPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float a = 1.5f;
    float b = .25;
    float c = 2.;
    float d = 1e-2;
    float e = 3.0E+1;
    half f = 0.5h;
    int g = 0x10;
    uint h = 12u;
    int i = -12;
    float j = 12.5;
    float sum = a + b + c + d + e * 0.01 + f + g / 16.0 + h / 12.0 + i / 24.0 + j / 25.0;
    return float4(texCoord * sum * 0.1, 0.0, 1.0);
}

technique Literals
{
    pass P0
    {
        VertexShader = compile vs_2_0 LiteralVS();
        PixelShader = compile ps_2_0 LiteralPS();
    }
}
