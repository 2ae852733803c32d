// Unary minus and plus on scalars, vectors and matrices; logical not on bool vectors.
float4x4 WorldViewProjection;
float3x3 NormalMatrix;
float3 LightDirection = float3(0.0, -1.0, 0.0);

float4 UnaryVS(float4 position : POSITION0, float3 normal : NORMAL0,
               out float3 outNormal : TEXCOORD0) : POSITION0
{
    outNormal = mul(-NormalMatrix, -normal);
    return mul(position, WorldViewProjection);
}

float4 UnaryPS(float3 normal : TEXCOORD0) : COLOR0
{
    float3 toLight = -LightDirection;
    float3 n = +normalize(normal);
    bool3 negative = n < 0.0;
    bool3 positive = !negative;
    float d = -(-dot(n, toLight));
    return float4((float3)positive * saturate(d), 1.0);
}

technique Unary
{
    pass P0
    {
        VertexShader = compile vs_2_0 UnaryVS();
        PixelShader = compile ps_2_0 UnaryPS();
    }
}
