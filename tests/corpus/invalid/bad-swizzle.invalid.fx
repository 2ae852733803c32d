// A swizzle mixing the xyzw and rgba sets, and one past the vector's size.
float4x4 WorldViewProjection;

float4 SwizzleVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 SwizzlePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = float4(texCoord, 0.0, 1.0);
    float2 mixed = color.xg;
    return float4(mixed, texCoord.z, 1.0);
}

technique Swizzle
{
    pass P0
    {
        VertexShader = compile vs_2_0 SwizzleVS();
        PixelShader = compile ps_2_0 SwizzlePS();
    }
}
