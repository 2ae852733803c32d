// A struct holding structs and an array, built up field by field and passed around.
float4x4 WorldViewProjection;

struct Surface
{
    float3 Albedo;
    float Roughness;
};

struct LightSample
{
    float3 Direction;
    float3 Radiance;
};

struct ShadingInput
{
    Surface Material;
    LightSample Lights[2];
    float3 Normal;
};

float3 ShadeAll(ShadingInput input)
{
    float3 sum = 0;
    for (int i = 0; i < 2; i++)
    {
        float ndotl = saturate(dot(input.Normal, -input.Lights[i].Direction));
        sum += input.Material.Albedo * input.Lights[i].Radiance * ndotl;
    }
    return sum * (1.0 - 0.5 * input.Material.Roughness);
}

float4 NestedVS(float4 position : POSITION0, inout float3 normal : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 NestedPS(float3 normal : TEXCOORD0) : COLOR0
{
    ShadingInput input;
    input.Material.Albedo = float3(0.8, 0.6, 0.4);
    input.Material.Roughness = 0.3;
    input.Lights[0].Direction = float3(0.0, -1.0, 0.0);
    input.Lights[0].Radiance = float3(1.0, 1.0, 1.0);
    input.Lights[1].Direction = normalize(float3(1.0, 0.0, -1.0));
    input.Lights[1].Radiance = float3(0.2, 0.2, 0.4);
    input.Normal = normalize(normal);
    return float4(ShadeAll(input), 1.0);
}

technique Nested
{
    pass P0
    {
        VertexShader = compile vs_3_0 NestedVS();
        PixelShader = compile ps_3_0 NestedPS();
    }
}
