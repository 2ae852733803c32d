// Matrix types: floatRxC of several shapes, halfRxC, matrix<T, R, C> and plain matrix
// (1xN and Nx1 shapes are not supported yet: invalid/one-row-matrix.invalid.fx).
matrix WorldViewProjection;
matrix<float, 4, 4> World;
float4x3 WorldRows3;
float3x4 Basis;
float2x2 Rotation2D;
half3x3 NormalMatrix;
matrix<float, 2, 3> Affine;
float4 RowVector;
float4 ColumnVector;

float4 MatrixVS(float4 position : POSITION0, float3 normal : NORMAL0,
                out float3 outNormal : TEXCOORD0, out float2 outUV : TEXCOORD1) : POSITION0
{
    float3 world = mul(position, WorldRows3);
    outNormal = mul(normal, (float3x3)NormalMatrix) + mul(Basis, position) * 0.0;
    outUV = mul(position.xy, Rotation2D) + mul(Affine, float3(position.xy, 1.0));
    float extra = mul(RowVector, ColumnVector);
    return mul(float4(world, 1.0), WorldViewProjection) + mul(position, World) * extra;
}

float4 MatrixPS(float3 normal : TEXCOORD0, float2 uv : TEXCOORD1) : COLOR0
{
    return float4(normalize(normal) * 0.5 + 0.5, frac(uv.x));
}

technique Matrices
{
    pass P0
    {
        VertexShader = compile vs_2_0 MatrixVS();
        PixelShader = compile ps_2_0 MatrixPS();
    }
}
