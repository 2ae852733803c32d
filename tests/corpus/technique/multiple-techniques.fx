// Several techniques sharing one vertex shader, each with its own pixel shader.
float4x4 WorldViewProjection;
float4 Color = float4(0.8, 0.2, 0.2, 1.0);

float4 SharedVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 FlatPS() : COLOR0 { return Color; }
float4 GradientPS(float2 texCoord : TEXCOORD0) : COLOR0 { return Color * texCoord.y; }
float4 InvertPS() : COLOR0 { return float4(1.0 - Color.rgb, Color.a); }

technique Flat
{
    pass P0
    {
        VertexShader = compile vs_2_0 SharedVS();
        PixelShader = compile ps_2_0 FlatPS();
    }
}

technique Gradient
{
    pass P0
    {
        VertexShader = compile vs_2_0 SharedVS();
        PixelShader = compile ps_2_0 GradientPS();
    }
}

technique Invert
{
    pass P0
    {
        VertexShader = compile vs_2_0 SharedVS();
        PixelShader = compile ps_2_0 InvertPS();
    }
}
