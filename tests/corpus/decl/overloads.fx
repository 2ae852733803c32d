// User functions overloaded by parameter type and count.
float4x4 WorldViewProjection;

float Luma(float3 color) { return dot(color, float3(0.299, 0.587, 0.114)); }
float Luma(float4 color) { return Luma(color.rgb) * color.a; }
float Luma(float r, float g, float b) { return Luma(float3(r, g, b)); }

float4 OverloadVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 OverloadPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = float4(texCoord, 0.5, 0.75);
    float a = Luma(color.rgb);
    float b = Luma(color);
    float c = Luma(texCoord.x, texCoord.y, 0.5);
    return float4(a, b, c, 1.0);
}

technique Overloads
{
    pass P0
    {
        VertexShader = compile vs_2_0 OverloadVS();
        PixelShader = compile ps_2_0 OverloadPS();
    }
}
