// A sampler passed to a helper function as a parameter.
float4x4 WorldViewProjection;
texture2D Source;
sampler2D SourceSampler = sampler_state { Texture = <Source>; AddressU = Clamp; AddressV = Clamp; };
float2 TexelSize = float2(1.0 / 256.0, 1.0 / 256.0);

float4 Box4(sampler2D s, float2 uv, float2 texel)
{
    return (tex2D(s, uv + float2(-0.5, -0.5) * texel) + tex2D(s, uv + float2(0.5, -0.5) * texel)
          + tex2D(s, uv + float2(-0.5, 0.5) * texel) + tex2D(s, uv + float2(0.5, 0.5) * texel)) * 0.25;
}

float4 ParamVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ParamPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return Box4(SourceSampler, texCoord, TexelSize);
}

technique SamplerParameter
{
    pass P0
    {
        VertexShader = compile vs_2_0 ParamVS();
        PixelShader = compile ps_2_0 ParamPS();
    }
}
