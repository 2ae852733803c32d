// One file for every MonoGame profile: SM4 reads Texture2D.Sample, OpenGL uses tex2D;
// the texture declaration itself comes from a macro.
#if SM4
    #define DECLARE_TEXTURE(Name, index) \
        Texture2D Name : register(t##index); \
        sampler Name##Sampler : register(s##index)
    #define SAMPLE_TEXTURE(Name, texCoord) Name.Sample(Name##Sampler, texCoord)
    #define PS_SHADERMODEL ps_4_0_level_9_1
    #define VS_SHADERMODEL vs_4_0_level_9_1
#elif OPENGL
    #define DECLARE_TEXTURE(Name, index) \
        texture2D Name; \
        sampler Name##Sampler : register(s##index) = sampler_state { Texture = (Name); }
    #define SAMPLE_TEXTURE(Name, texCoord) tex2D(Name##Sampler, texCoord)
    #define PS_SHADERMODEL ps_3_0
    #define VS_SHADERMODEL vs_3_0
    #define SV_POSITION POSITION
#else
    #error unknown profile
#endif

DECLARE_TEXTURE(Albedo, 0);
DECLARE_TEXTURE(Overlay, 1);
float4x4 WorldViewProjection;

struct VSOutput
{
    float4 Position : SV_POSITION;
    float2 TexCoord : TEXCOORD0;
};

VSOutput ProfileVS(float4 position : POSITION0, float2 texCoord : TEXCOORD0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.TexCoord = texCoord;
    return output;
}

float4 ProfilePS(VSOutput input) : COLOR0
{
    float4 albedo = SAMPLE_TEXTURE(Albedo, input.TexCoord);
    float4 overlay = SAMPLE_TEXTURE(Overlay, input.TexCoord);
    return lerp(albedo, overlay, overlay.a);
}

technique Profiles
{
    pass P0
    {
        VertexShader = compile VS_SHADERMODEL ProfileVS();
        PixelShader = compile PS_SHADERMODEL ProfilePS();
    }
}
