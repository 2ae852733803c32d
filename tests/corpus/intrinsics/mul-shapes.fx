// mul() in every shape: row vector by matrix, matrix by column vector, matrix by matrix,
// scalar by vector, vector by vector (a dot product) and the truncating mixed sizes.
float4x4 World;
float4x4 ViewProjection;
float3x3 NormalMatrix;
float4x3 WorldAffine;
float Scale = 2.0;

struct VSOutput
{
    float4 Position : POSITION0;
    float3 Normal : TEXCOORD0;
    float3 Extra : TEXCOORD1;
};

VSOutput MulVS(float4 position : POSITION0, float3 normal : NORMAL0)
{
    VSOutput output;
    float4x4 worldViewProjection = mul(World, ViewProjection);
    output.Position = mul(position, worldViewProjection);
    float3 n1 = mul(normal, NormalMatrix);
    float3 n2 = mul(NormalMatrix, normal);
    float3x3 twice = mul(NormalMatrix, NormalMatrix);
    output.Normal = mul(n1 + n2, twice);
    float3 affine = mul(position, WorldAffine);
    float3 truncated = mul(normal, World);
    float4 columns = mul(World, position);
    float d = mul(normal, normal);
    float3 scaled = mul(Scale, normal);
    output.Extra = affine + truncated + columns.xyz + d + scaled;
    return output;
}

float4 MulPS(float3 normal : TEXCOORD0, float3 extra : TEXCOORD1) : COLOR0
{
    return float4(normalize(normal) * 0.5 + 0.5, frac(extra.x));
}

technique Mul
{
    pass P0
    {
        VertexShader = compile vs_2_0 MulVS();
        PixelShader = compile ps_2_0 MulPS();
    }
}
