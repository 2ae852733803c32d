// Global, local and parameter arrays, indexed by constants, loops and inputs (arrays of
// arrays are not supported on GLSL 330: invalid/arrays-of-arrays.invalid.fx).
float4x4 ViewProjection;
float4x4 Instances[8];
float4 Palette[4];
static const float2 Taps[4] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 }, { 1.0, 1.0 } };

float Average(float values[4])
{
    float sum = 0.0;
    for (int i = 0; i < 4; i++)
    {
        sum += values[i];
    }
    return sum * 0.25;
}

struct VSOutput
{
    float4 Position : POSITION0;
    float4 Color : COLOR0;
};

VSOutput ArrayVS(float4 position : POSITION0, float instance : TEXCOORD1)
{
    VSOutput output;
    int index = (int)instance;
    output.Position = mul(mul(position, Instances[index]), ViewProjection);
    output.Color = Palette[index % 4];
    return output;
}

float4 ArrayPS(float4 color : COLOR0) : COLOR0
{
    float weights[4];
    float grid[4] = { 0.1, 0.2, 0.3, 0.4 };
    for (int i = 0; i < 4; i++)
    {
        weights[i] = dot(Taps[i], color.rg) + grid[(i / 2) * 2 + i % 2];
    }
    return color * Average(weights);
}

technique Arrays
{
    pass P0
    {
        VertexShader = compile vs_3_0 ArrayVS();
        PixelShader = compile ps_3_0 ArrayPS();
    }
}
