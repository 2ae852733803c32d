// transpose and determinant, e.g. for an inverse-transpose normal matrix of a rotation.
float4x4 World;
float4x4 ViewProjection;

float4 MatrixFnVS(float4 position : POSITION0, float3 normal : NORMAL0,
                  out float3 outNormal : TEXCOORD0, out float outDet : TEXCOORD1) : POSITION0
{
    float3x3 rotation = (float3x3)World;
    float3x3 inverseTranspose = transpose(transpose(rotation));
    outNormal = mul(normal, inverseTranspose);
    outDet = determinant(rotation);
    return mul(mul(position, World), ViewProjection);
}

float4 MatrixFnPS(float3 normal : TEXCOORD0, float det : TEXCOORD1) : COLOR0
{
    float3 n = normalize(normal) * sign(det);
    return float4(n * 0.5 + 0.5, 1.0);
}

technique MatrixFunctions
{
    pass P0
    {
        VertexShader = compile vs_2_0 MatrixFnVS();
        PixelShader = compile ps_2_0 MatrixFnPS();
    }
}
