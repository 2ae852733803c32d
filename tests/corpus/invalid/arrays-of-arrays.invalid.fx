// Arrays of arrays are valid HLSL but GLSL 330 has none: a located "not supported" error.
float4 GridPS(float2 uv : TEXCOORD0) : COLOR0
{
    float grid[2][2] = { { 0.1, 0.2 }, { 0.3, 0.4 } };
    return grid[1][0] * uv.x;
}

technique Grid
{
    pass P0
    {
        PixelShader = compile ps_2_0 GridPS();
    }
}
