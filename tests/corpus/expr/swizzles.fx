// Swizzles: .xyzw and .rgba sets, repeats, reordering, scalar swizzles and masked writes.
float4x4 WorldViewProjection;
float4 Base = float4(0.1, 0.2, 0.3, 0.4);

float4 SwizzleVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    float4 p = position;
    p.xy = p.yx;
    p.zw = position.zw;
    return mul(p.xyzw, WorldViewProjection);
}

float4 SwizzlePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = Base.wzyx;
    color.rg = texCoord.yx;
    color.b = Base.a;
    float3 grey = color.ggg;
    float level = texCoord.x;
    float4 splat = level.xxxx;
    float2 one = level.r.xx;
    color.ar = grey.rb + one;
    return color.rgba * 0.5 + splat.bgra * 0.25 + Base.xxyy * 0.25;
}

technique Swizzles
{
    pass P0
    {
        VertexShader = compile vs_2_0 SwizzleVS();
        PixelShader = compile ps_2_0 SwizzlePS();
    }
}
