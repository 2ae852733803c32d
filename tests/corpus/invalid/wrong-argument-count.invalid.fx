// A user function called with too few arguments.
float4x4 WorldViewProjection;

float3 Tone(float3 color, float exposure)
{
    return color * exposure / (1.0 + color * exposure);
}

float4 CountVS(float4 position : POSITION0, inout float3 color : COLOR0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 CountPS(float3 color : COLOR0) : COLOR0
{
    return float4(Tone(color), 1.0);
}

technique Count
{
    pass P0
    {
        VertexShader = compile vs_2_0 CountVS();
        PixelShader = compile ps_2_0 CountPS();
    }
}
