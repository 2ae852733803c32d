// Vector types: floatN, halfN, intN, uintN, boolN, vector<T, N> and plain vector.
float4x4 WorldViewProjection;
float1 Single = 0.5;
half2 Pair = half2(0.25, 0.75);
vector<float, 3> Direction = { 0.0, 0.0, 1.0 };
vector<half, 2> Scale2 = { 1.0, 2.0 };
vector Color = { 1.0, 0.5, 0.25, 1.0 };
int3 Cells = int3(4, 4, 1);
uint2 Size = uint2(256, 128);
bool4 Channels = bool4(true, true, false, true);

float4 VectorVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 VectorPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float2 texel = texCoord * (float2)Size;
    vector<float, 2> grid = floor(texCoord * float2(Cells.xy)) / float2(Cells.xy);
    float3 lit = Direction * Single.x + float3(Pair * Scale2, 0.0);
    float4 masked = Color * (float4)Channels;
    return masked * float4(lit + float3(grid, 0.0) + texel.xyx * 0.0, 1.0);
}

technique Vectors
{
    pass P0
    {
        VertexShader = compile vs_2_0 VectorVS();
        PixelShader = compile ps_2_0 VectorPS();
    }
}
