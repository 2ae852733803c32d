// Explicit constant and sampler registers, plain and with a shader-stage target.
float4x4 WorldViewProjection : register(c0);
float4 DiffuseColor : register(c4);
float4 FogVector : register(vs, c15);
float3 FogColor : register(ps, c1);
float4x3 Bones[4] : register(vs, c20);

texture2D DiffuseTexture;
sampler2D DiffuseSampler : register(s0) = sampler_state
{
    Texture = <DiffuseTexture>;
};
sampler2D DetailSampler : register(ps, s1);

struct VSOutput
{
    float4 Position : POSITION0;
    float2 TexCoord : TEXCOORD0;
    float Fog : TEXCOORD1;
};

VSOutput RegisterVS(float4 position : POSITION0, float2 texCoord : TEXCOORD0,
                    int4 indices : BLENDINDICES0)
{
    VSOutput output;
    float3 skinned = mul(position, Bones[indices.x]);
    output.Position = mul(float4(skinned, 1.0), WorldViewProjection);
    output.TexCoord = texCoord;
    output.Fog = saturate(dot(position, FogVector));
    return output;
}

float4 RegisterPS(float2 texCoord : TEXCOORD0, float fog : TEXCOORD1) : COLOR0
{
    float4 color = tex2D(DiffuseSampler, texCoord) * tex2D(DetailSampler, texCoord * 8.0);
    color *= DiffuseColor;
    color.rgb = lerp(color.rgb, FogColor, fog);
    return color;
}

technique Registers
{
    pass P0
    {
        VertexShader = compile vs_2_0 RegisterVS();
        PixelShader = compile ps_2_0 RegisterPS();
    }
}
