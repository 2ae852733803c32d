// Arithmetic operators and their precedence and associativity, without extra parentheses.
float4x4 WorldViewProjection;
float A = 2.0;
float B = 3.0;
float C = 4.0;

float4 PrecedenceVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 PrecedencePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float x = A + B * C - A / B;
    float y = A - B - C;
    float z = A / B / C;
    float w = fmod(texCoord.x * C, A) + texCoord.y * A % B;
    float v = -A * -B + +C;
    float u = (A + B) * (C - A) / (B + C);
    return float4(x, y, z, w + v + u) * 0.01;
}

technique Precedence
{
    pass P0
    {
        VertexShader = compile vs_2_0 PrecedenceVS();
        PixelShader = compile ps_2_0 PrecedencePS();
    }
}
