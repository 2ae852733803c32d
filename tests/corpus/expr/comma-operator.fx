// The comma operator in for-loop clauses and in a parenthesised expression.
float4x4 WorldViewProjection;

float4 CommaVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 CommaPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float a = 0.0;
    float b = 1.0;
    int i;
    int j;
    for (i = 0, j = 3; i < j; i++, j--)
    {
        a += texCoord.x;
        b -= 0.1;
    }
    float c = (a *= 0.5, b + a);
    return float4(a, b, c, 1.0);
}

technique Comma
{
    pass P0
    {
        VertexShader = compile vs_3_0 CommaVS();
        PixelShader = compile ps_3_0 CommaPS();
    }
}
