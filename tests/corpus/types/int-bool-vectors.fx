// Integer and boolean vectors: arithmetic, comparisons giving bool vectors, any() and all().
float4x4 WorldViewProjection;
int2 GridSize = int2(8, 8);

float4 IntBoolVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 IntBoolPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    int2 cell = (int2)(texCoord * GridSize);
    int2 twice = cell * 2 + int2(1, 0);
    bool2 inside = texCoord < float2(0.5, 0.5);
    bool3 bright = float3(texCoord, 0.5) > 0.25;
    bool edge = any(cell == int2(0, 0)) || all(inside);
    float3 color = (float3)bright * (edge ? 0.5 : 1.0);
    return float4(color, (float)(twice.x + twice.y) / 32.0);
}

technique IntBool
{
    pass P0
    {
        VertexShader = compile vs_3_0 IntBoolVS();
        PixelShader = compile ps_3_0 IntBoolPS();
    }
}
