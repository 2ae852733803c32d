// Each array dimension is within fxc's 1-65536, but the totals are past what any shader
// stage holds: an array of structs of arrays, a struct of two large arrays, a matrix array.
struct Cell
{
    float4 Samples[65536];
};
Cell Grid[65536];

struct Palette
{
    float4 Colors[65536];
    float4 Extra[4];
};

float4x4 Bones[65536];

float4 Lookup[65536]; // the largest one array may be: 65536 float4

float4 PS() : COLOR0
{
    return Grid[1].Samples[2] + Bones[3][0] + Lookup[4];
}

technique Main
{
    pass P0 { PixelShader = compile ps_3_0 PS(); }
}
