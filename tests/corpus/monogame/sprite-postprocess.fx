// A SpriteBatch-style post-process: the sprite vertex shader (MatrixTransform, inout
// parameters) and a sepia pixel shader reading a Texture2D through a sampler2D.
#if OPENGL
    #define SV_POSITION POSITION
    #define VS_SHADERMODEL vs_3_0
    #define PS_SHADERMODEL ps_3_0
#else
    #define VS_SHADERMODEL vs_4_0_level_9_1
    #define PS_SHADERMODEL ps_4_0_level_9_1
#endif

float4x4 MatrixTransform : register(vs, c0);
float Amount = 1.0;

Texture2D SpriteTexture;
sampler2D SpriteTextureSampler = sampler_state
{
    Texture = <SpriteTexture>;
};

void SpriteVertexShader(inout float4 color : COLOR0,
                        inout float2 texCoord : TEXCOORD0,
                        inout float4 position : SV_POSITION)
{
    position = mul(position, MatrixTransform);
}

float4 SepiaPS(float4 color : COLOR0, float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 source = tex2D(SpriteTextureSampler, texCoord) * color;
    float3 sepia = float3(dot(source.rgb, float3(0.393, 0.769, 0.189)),
                          dot(source.rgb, float3(0.349, 0.686, 0.168)),
                          dot(source.rgb, float3(0.272, 0.534, 0.131)));
    return float4(lerp(source.rgb, sepia, Amount), source.a);
}

technique SpriteSepia
{
    pass P0
    {
        VertexShader = compile VS_SHADERMODEL SpriteVertexShader();
        PixelShader = compile PS_SHADERMODEL SepiaPS();
    }
};
