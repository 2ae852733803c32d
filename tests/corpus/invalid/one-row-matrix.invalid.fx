// float1x4 and float4x1 are valid HLSL; GLSL has no 1xN matrices, so fxcompat says so.
float1x4 RowVector;
float4x1 ColumnVector;

float4 RowPS() : COLOR0
{
    return mul(RowVector, ColumnVector)._m00;
}

technique Rows
{
    pass P0
    {
        PixelShader = compile ps_2_0 RowPS();
    }
}
