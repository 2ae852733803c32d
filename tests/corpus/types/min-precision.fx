// SM4 minimum-precision types.
float4x4 WorldViewProjection;

float4 MinVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : SV_Position
{
    return mul(position, WorldViewProjection);
}

float4 MinPS(float4 position : SV_Position, float2 texCoord : TEXCOORD0) : SV_Target
{
    min16float2 uv = (min16float2)texCoord;
    min10float scale = 2.0;
    min16int steps = 4;
    min16uint mask = 1;
    min16float2 cells = floor(uv * scale * steps) / steps;
    return float4(cells, (float)mask, 1.0);
}

technique MinPrecision
{
    pass P0
    {
        VertexShader = compile vs_4_0 MinVS();
        PixelShader = compile ps_4_0 MinPS();
    }
}
