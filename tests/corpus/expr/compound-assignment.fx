// Compound assignment to scalars, vectors, swizzles, struct fields and array elements.
float4x4 WorldViewProjection;

struct Accumulator
{
    float3 Sum;
    float Count;
};

float4 CompoundVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 CompoundPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    Accumulator acc;
    acc.Sum = 0;
    acc.Count = 0;
    float values[2] = { 0.5, 0.25 };
    float4 color = float4(texCoord, 0.5, 1.0);
    color += 0.1;
    color -= float4(0.05, 0.05, 0.05, 0.0);
    color *= 1.5;
    color /= 2.0;
    color.xy *= texCoord;
    color.z %= 0.3;
    acc.Sum += color.rgb;
    acc.Count += 1.0;
    values[1] *= 2.0;
    return float4(acc.Sum / acc.Count * values[0] * values[1], color.a);
}

technique Compound
{
    pass P0
    {
        VertexShader = compile vs_2_0 CompoundVS();
        PixelShader = compile ps_2_0 CompoundPS();
    }
}
