// A float3 cannot initialise a float4x4.
float4x4 WorldViewProjection;

float4 MismatchVS(float4 position : POSITION0, float3 normal : NORMAL0) : POSITION0
{
    float4x4 transform = normal;
    return mul(position, transform);
}

float4 MismatchPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique Mismatch
{
    pass P0
    {
        VertexShader = compile vs_2_0 MismatchVS();
        PixelShader = compile ps_2_0 MismatchPS();
    }
}
