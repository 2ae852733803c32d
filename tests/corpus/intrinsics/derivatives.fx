// ddx, ddy and fwidth for screen-space anti-aliased grid lines.
float4x4 WorldViewProjection;
float GridScale = 10.0;

float4 DerivVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 DerivPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float2 grid = texCoord * GridScale;
    float2 width = fwidth(grid);
    float2 slope = abs(ddx(grid)) + abs(ddy(grid));
    float2 lines = saturate(abs(frac(grid - 0.5) - 0.5) / width);
    float gridLine = 1.0 - min(lines.x, lines.y);
    return float4(gridLine.xxx, 1.0) + float4(slope, 0.0, 0.0) * 0.01;
}

technique Derivatives
{
    pass P0
    {
        VertexShader = compile vs_3_0 DerivVS();
        PixelShader = compile ps_3_0 DerivPS();
    }
}
