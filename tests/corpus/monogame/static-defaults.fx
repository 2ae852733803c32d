// static globals with initializers and any(): MonoGame loses these defaults on OpenGL.
#if OPENGL
    #define SV_POSITION POSITION
    #define VS_SHADERMODEL vs_3_0
    #define PS_SHADERMODEL ps_3_0
#else
    #define VS_SHADERMODEL vs_4_0_level_9_1
    #define PS_SHADERMODEL ps_4_0_level_9_1
#endif

float4x4 MatrixTransform;
static float4 Stripes[3] =
{
    float4(1.0, 0.2, 0.2, 1.0),
    float4(0.2, 1.0, 0.2, 1.0),
    float4(0.2, 0.2, 1.0, 1.0),
};
static float StripeWidth = 1.0 / 3.0;

struct VSOutput
{
    float4 Position : SV_POSITION;
    float4 Color : COLOR0;
    float2 TexCoord : TEXCOORD0;
};

VSOutput StripeVS(float4 position : POSITION0, float4 color : COLOR0, float2 texCoord : TEXCOORD0)
{
    VSOutput output;
    output.Position = mul(position, MatrixTransform);
    output.Color = color;
    output.TexCoord = texCoord;
    return output;
}

float4 StripePS(VSOutput input) : COLOR0
{
    int index = (int)(input.TexCoord.x / StripeWidth);
    float4 stripe = Stripes[2];
    for (int i = 0; i < 2; i++)
    {
        if (index == i)
            stripe = Stripes[i];
    }
    if (any(input.Color.rgb < 0.01))
        stripe.rgb *= 0.5;
    return stripe * input.Color;
}

technique Striped
{
    pass P0
    {
        VertexShader = compile VS_SHADERMODEL StripeVS();
        PixelShader = compile PS_SHADERMODEL StripePS();
    }
}
