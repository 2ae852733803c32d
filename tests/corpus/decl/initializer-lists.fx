// Brace initializers for vectors, matrices, arrays and a static struct.
float4x4 WorldViewProjection;

float4 Tint = { 1.0, 0.5, 0.25, 1.0 };
float3x3 ColorMatrix = { 0.393, 0.769, 0.189,
                         0.349, 0.686, 0.168,
                         0.272, 0.534, 0.131 };
float Kernel[3] = { 0.25, 0.5, 0.25 };
float2 Offsets[2] = { { -1.0, 0.0 }, { 1.0, 0.0 } };

struct Material
{
    float3 Diffuse;
    float Shininess;
};

static const Material DefaultMaterial = { { 0.8, 0.8, 0.8 }, 16.0 };

float4 ListVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ListPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float3 color = Tint.rgb * DefaultMaterial.Diffuse;
    float blur = Kernel[0] * texCoord.x + Kernel[1] + Kernel[2] * texCoord.y;
    float2 shifted = texCoord + Offsets[0] * 0.01 + Offsets[1] * 0.02;
    return float4(mul(color * blur, ColorMatrix) + shifted.xyx * 0.0, 1.0);
}

technique Lists
{
    pass P0
    {
        VertexShader = compile vs_2_0 ListVS();
        PixelShader = compile ps_2_0 ListPS();
    }
}
