// typedef of vector, matrix, const and struct types, used for globals, fields and functions.
typedef float3 Color3;
typedef float4x4 Transform;
typedef const float Constant;

struct LightData
{
    Color3 Color;
    float3 Direction;
};
typedef LightData Light;

Transform WorldViewProjection;
Color3 Ambient = { 0.05, 0.05, 0.1 };
static Constant Intensity = 0.8;

Color3 Shade(Light light, float3 normal)
{
    return light.Color * saturate(dot(normal, -light.Direction)) * Intensity;
}

float4 TypedefVS(float4 position : POSITION0, inout float3 normal : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 TypedefPS(float3 normal : TEXCOORD0) : COLOR0
{
    Light key;
    key.Color = Color3(1.0, 0.9, 0.8);
    key.Direction = normalize(float3(-1.0, -1.0, 0.5));
    return float4(Ambient + Shade(key, normalize(normal)), 1.0);
}

technique Typedefs
{
    pass P0
    {
        VertexShader = compile vs_2_0 TypedefVS();
        PixelShader = compile ps_2_0 TypedefPS();
    }
}
