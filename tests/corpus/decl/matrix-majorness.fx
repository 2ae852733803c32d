// row_major and column_major on matrix parameters and a local.
row_major float4x4 WorldRows;
column_major float4x4 ViewProjectionColumns;
row_major float3x4 Skin;

float4 MajorVS(float4 position : POSITION0, float3 normal : NORMAL0,
               out float3 outNormal : TEXCOORD0) : POSITION0
{
    row_major float3x3 rotation = (float3x3)WorldRows;
    outNormal = mul(normal, rotation) + mul(Skin, position).xyz * 0.0;
    return mul(mul(position, WorldRows), ViewProjectionColumns);
}

float4 MajorPS(float3 normal : TEXCOORD0) : COLOR0
{
    return float4(normalize(normal) * 0.5 + 0.5, 1.0);
}

technique Majorness
{
    pass P0
    {
        VertexShader = compile vs_2_0 MajorVS();
        PixelShader = compile ps_2_0 MajorPS();
    }
}
