// Two independent mistakes in two functions; both should be reported.
float4x4 WorldViewProjection;

float4 TwoVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjektion);
}

float4 TwoPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4x4 m = texCoord;
    return m[0];
}

technique Two
{
    pass P0
    {
        VertexShader = compile vs_2_0 TwoVS();
        PixelShader = compile ps_2_0 TwoPS();
    }
}
