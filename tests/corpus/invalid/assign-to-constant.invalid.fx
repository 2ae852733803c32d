// Assigning to a 'static const' global and to the result of a function call.
float4x4 WorldViewProjection;
static const float Scale = 2.0;

float4 ConstVS(float4 position : POSITION0) : POSITION0
{
    Scale = 3.0;
    normalize(position.xyz) = float3(0.0, 0.0, 1.0);
    return mul(position * Scale, WorldViewProjection);
}

float4 ConstPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}

technique Const
{
    pass P0
    {
        VertexShader = compile vs_2_0 ConstVS();
        PixelShader = compile ps_2_0 ConstPS();
    }
}
