// '*' on vectors and matrices is per component (not mul); mixed scalar, vector and matrix.
float4x4 WorldViewProjection;
float3x3 Weights;
float3x3 Mask;

float4 ComponentVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ComponentPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float3x3 blended = Weights * Mask + 0.5;
    float3x3 scaled = blended / 2.0 - Mask * texCoord.x;
    float3 v = float3(texCoord, 1.0) * float3(2.0, 3.0, 4.0) / float3(4.0, 3.0, 2.0);
    return float4(scaled[0] + scaled[1] * v + scaled[2] - v, 1.0);
}

technique Componentwise
{
    pass P0
    {
        VertexShader = compile vs_2_0 ComponentVS();
        PixelShader = compile ps_2_0 ComponentPS();
    }
}
