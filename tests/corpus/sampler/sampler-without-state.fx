// Samplers declared with no sampler_state, one bound to a register; the texture is set on them.
float4x4 WorldViewProjection;
sampler2D BaseSampler;
sampler2D OverlaySampler : register(s1);
sampler PlainSampler;

float4 BareVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 BarePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 base = tex2D(BaseSampler, texCoord);
    float4 overlay = tex2D(OverlaySampler, texCoord);
    float4 plain = tex2D(PlainSampler, texCoord);
    return lerp(base, overlay, overlay.a) * plain;
}

technique Bare
{
    pass P0
    {
        VertexShader = compile vs_2_0 BareVS();
        PixelShader = compile ps_2_0 BarePS();
    }
}
