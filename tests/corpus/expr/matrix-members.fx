// Matrix element members: ._m00 (zero-based) and ._11 (one-based), single and swizzled.
float4x4 World;
float4x4 ViewProjection;

float4 MemberVS(float4 position : POSITION0, out float3 outColor : TEXCOORD0) : POSITION0
{
    float4x4 world = World;
    float3 translation = world._m30_m31_m32;
    float3 translationAgain = world._41_42_43;
    float scaleX = world._m00;
    float scaleY = world._22;
    world._m30 = 0.0;
    world._42_43 = float2(0.0, 0.0);
    outColor = (translation + translationAgain) * 0.5 + float3(scaleX, scaleY, world._m33);
    return mul(mul(position, world), ViewProjection);
}

float4 MemberPS(float3 color : TEXCOORD0) : COLOR0
{
    return float4(frac(color), 1.0);
}

technique Members
{
    pass P0
    {
        VertexShader = compile vs_2_0 MemberVS();
        PixelShader = compile ps_2_0 MemberPS();
    }
}
