// The pass block is never closed: the file ends inside the technique.
float4x4 WorldViewProjection;

float4 OpenVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 OpenPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique Unclosed
{
    pass P0
    {
        VertexShader = compile vs_2_0 OpenVS();
        PixelShader = compile ps_2_0 OpenPS();
}
