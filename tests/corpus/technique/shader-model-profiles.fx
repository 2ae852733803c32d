// The same shaders compiled for several shader-model profiles.
float4x4 WorldViewProjection;

float4 ProfileVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ProfilePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return float4(texCoord, 0.0, 1.0);
}

technique SM1
{
    pass P0
    {
        VertexShader = compile vs_1_1 ProfileVS();
        PixelShader = compile ps_1_4 ProfilePS();
    }
}

technique SM2x
{
    pass P0
    {
        VertexShader = compile vs_2_a ProfileVS();
        PixelShader = compile ps_2_b ProfilePS();
    }
}

technique SM3
{
    pass P0
    {
        VertexShader = compile vs_3_0 ProfileVS();
        PixelShader = compile ps_3_0 ProfilePS();
    }
}

technique SM4Level9
{
    pass P0
    {
        VertexShader = compile vs_4_0_level_9_1 ProfileVS();
        PixelShader = compile ps_4_0_level_9_1 ProfilePS();
    }
}
