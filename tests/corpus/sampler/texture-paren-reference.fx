// Texture = (T) in parentheses, as VertexTexture-style effects write it.
float4x4 WorldViewProjection;
texture2D Heights;

sampler2D HeightSampler = sampler_state
{
    Texture = (Heights);
    MinFilter = Linear;
    MagFilter = Linear;
};

float4 ParenVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ParenPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float h = tex2D(HeightSampler, texCoord).r;
    return float4(h, h, h, 1.0);
}

technique Paren
{
    pass P0
    {
        VertexShader = compile vs_2_0 ParenVS();
        PixelShader = compile ps_2_0 ParenPS();
    }
}
