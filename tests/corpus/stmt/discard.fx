// discard in a pixel shader, inside a condition.
float4x4 WorldViewProjection;
texture2D Mask;
sampler2D MaskSampler = sampler_state { Texture = <Mask>; };
float Cutoff = 0.5;

float4 DiscardVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 DiscardPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = tex2D(MaskSampler, texCoord);
    if (color.a < Cutoff)
    {
        discard;
    }
    return color;
}

technique Cutout
{
    pass P0
    {
        VertexShader = compile vs_2_0 DiscardVS();
        PixelShader = compile ps_2_0 DiscardPS();
    }
}
