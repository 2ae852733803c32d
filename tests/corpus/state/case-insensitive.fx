// State names and values in any letter case.
float4x4 WorldViewProjection;
float4 Color = float4(1.0, 0.5, 0.25, 0.5);

float4 StateVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 StatePS() : COLOR0
{
    return Color;
}

technique AnyCase
{
    pass P0
    {
        alphablendenable = TRUE;
        SRCBLEND = srcalpha;
        destblend = INVSRCALPHA;
        cullmode = none;
        ZFUNC = lessequal;
        zwriteenable = False;
        VertexShader = compile vs_2_0 StateVS();
        PixelShader = compile ps_2_0 StatePS();
    }
}
