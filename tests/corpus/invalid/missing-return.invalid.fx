// A pixel shader that can end without returning its colour.
float4x4 WorldViewProjection;

float4 ReturnVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ReturnPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    if (texCoord.x > 0.5)
    {
        return float4(1.0, 1.0, 1.0, 1.0);
    }
}

technique Return
{
    pass P0
    {
        VertexShader = compile vs_2_0 ReturnVS();
        PixelShader = compile ps_2_0 ReturnPS();
    }
}
