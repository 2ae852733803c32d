// A depth-only pre-pass with PixelShader = NULL, followed by a normal shading pass.
float4x4 WorldViewProjection;
float4 Color = float4(1.0, 1.0, 1.0, 1.0);

float4 DepthVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ShadePS() : COLOR0 { return Color; }

technique DepthPrepass
{
    pass Depth
    {
        ColorWriteEnable = 0;
        VertexShader = compile vs_2_0 DepthVS();
        PixelShader = NULL;
    }
    pass Shade
    {
        ZFunc = LessEqual;
        ZWriteEnable = false;
        VertexShader = compile vs_2_0 DepthVS();
        PixelShader = compile ps_2_0 ShadePS();
    }
}
