// Half-precision arithmetic in a pixel shader, mixed with float.
float4x4 WorldViewProjection;
texture2D Base;
sampler2D BaseSampler = sampler_state { Texture = <Base>; };
half4 Tint = half4(1.0, 0.9, 0.8, 1.0);
half Exposure = 1.5;

float4 HalfVS(float4 position : POSITION0, inout half2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

half4 HalfPS(half2 texCoord : TEXCOORD0) : COLOR0
{
    half4 color = tex2D(BaseSampler, texCoord) * Tint;
    half3 mapped = color.rgb * Exposure / (1.0h + color.rgb * Exposure);
    return half4(mapped, color.a);
}

technique Half
{
    pass P0
    {
        VertexShader = compile vs_2_0 HalfVS();
        PixelShader = compile ps_2_0 HalfPS();
    }
}
