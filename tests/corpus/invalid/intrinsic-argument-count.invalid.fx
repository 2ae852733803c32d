// lerp() takes three arguments; this call passes two.
float4x4 WorldViewProjection;
float4 From = float4(0.0, 0.0, 0.0, 1.0);
float4 To = float4(1.0, 1.0, 1.0, 1.0);

float4 LerpVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 LerpPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return lerp(From, To);
}

technique Lerp
{
    pass P0
    {
        VertexShader = compile vs_2_0 LerpVS();
        PixelShader = compile ps_2_0 LerpPS();
    }
}
