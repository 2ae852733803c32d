// C-style casts: vector truncation, scalar conversions, matrix truncation and (Struct)0.
float4x4 World;
float4x4 ViewProjection;

struct VSOutput
{
    float4 Position : POSITION0;
    float3 Normal : TEXCOORD0;
    float2 TexCoord : TEXCOORD1;
};

VSOutput CastVS(float4 position : POSITION0, float4 normal : NORMAL0, float2 texCoord : TEXCOORD0)
{
    VSOutput output = (VSOutput)0;
    float4 world = mul(position, World);
    output.Position = mul(world, ViewProjection);
    output.Normal = mul((float3)normal, (float3x3)World);
    output.TexCoord = (float2)texCoord;
    return output;
}

float4 CastPS(float3 normal : TEXCOORD0, float2 texCoord : TEXCOORD1) : COLOR0
{
    int cell = (int)(texCoord.x * 8.0);
    float shade = (float)cell / 8.0;
    bool odd = (bool)(cell % 2);
    float3 n = (float3)normalize(normal);
    half4 color = (half4)float4(n * 0.5 + 0.5, 1.0);
    return (float4)color * (odd ? shade : 1.0 - shade);
}

technique Casts
{
    pass P0
    {
        VertexShader = compile vs_3_0 CastVS();
        PixelShader = compile ps_3_0 CastPS();
    }
}
