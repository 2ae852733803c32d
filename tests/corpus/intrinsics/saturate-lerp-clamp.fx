// saturate, lerp with scalar and vector weights, clamp, min, max, step and smoothstep.
float4x4 WorldViewProjection;
float4 Low = float4(0.1, 0.2, 0.3, 1.0);
float4 High = float4(0.9, 0.8, 0.7, 1.0);

float4 RangeVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 RangePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float t = saturate(texCoord.x * 1.5 - 0.25);
    float4 blend = lerp(Low, High, t);
    float4 perChannel = lerp(Low, High, float4(texCoord, t, 1.0));
    float2 limited = clamp(texCoord * 2.0, 0.25, float2(0.75, 1.0));
    float edge = step(0.5, texCoord.y);
    float soft = smoothstep(0.2, 0.8, texCoord.x);
    float3 extremes = max(min(blend.rgb, perChannel.rgb), float3(limited, edge));
    return float4(saturate(extremes * soft), 1.0);
}

technique Range
{
    pass P0
    {
        VertexShader = compile vs_2_0 RangeVS();
        PixelShader = compile ps_2_0 RangePS();
    }
}
