// A post-process effect as MonoGame users write it for SpriteBatch: only a pixel shader;
// SpriteBatch supplies the vertex shader.
#if OPENGL
    #define PS_SHADERMODEL ps_3_0
#else
    #define PS_SHADERMODEL ps_4_0_level_9_1
#endif

sampler2D TextureSampler : register(s0);
float Threshold = 0.6;

float4 BrightPassPS(float4 color : COLOR0, float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 source = tex2D(TextureSampler, texCoord) * color;
    float luma = dot(source.rgb, float3(0.2126, 0.7152, 0.0722));
    return source * saturate((luma - Threshold) / (1.0 - Threshold));
}

technique BrightPass
{
    pass P0
    {
        PixelShader = compile PS_SHADERMODEL BrightPassPS();
    }
}
