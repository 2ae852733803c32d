// Initializers written as constructors, a scalar splat and a scalar-to-matrix zero.
float4x4 World = float4x4(1, 0, 0, 0,
                          0, 1, 0, 0,
                          0, 0, 1, 0,
                          0, 0, 0, 1);
float4x4 ViewProjection;
float4 AmbientColor = float4(0.1, 0.1, 0.15, 1.0);
float3 Scale = 0.5;
float2 Offset = float2(0.25, 0.25);
float3x3 Zero3 = 0;

float4 CtorVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    float4 world = mul(float4(position.xyz * Scale, 1.0), World);
    return mul(world, ViewProjection);
}

float4 CtorPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float3 tinted = mul(float3(texCoord + Offset, 1.0), Zero3) + AmbientColor.rgb;
    return float4(tinted, AmbientColor.a);
}

technique Constructors
{
    pass P0
    {
        VertexShader = compile vs_2_0 CtorVS();
        PixelShader = compile ps_2_0 CtorPS();
    }
}
