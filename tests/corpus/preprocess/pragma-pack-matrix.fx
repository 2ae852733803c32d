// '#pragma pack_matrix(row_major)' changes how matrix parameters are laid out in registers.
#pragma pack_matrix(row_major)

float4x4 WorldViewProjection;

float4 PackedVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 PackedPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique RowMajor
{
    pass P0
    {
        VertexShader = compile vs_2_0 PackedVS();
        PixelShader = compile ps_2_0 PackedPS();
    }
}
