// Vector and matrix constructors from scalars, vectors and mixtures of both.
float4x4 WorldViewProjection;
float Angle = 0.5;

float4 CtorVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 CtorPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float s = sin(Angle);
    float c = cos(Angle);
    float2x2 rotation = float2x2(c, -s, s, c);
    float2 turned = mul(texCoord - 0.5, rotation) + 0.5;
    float3x3 basis = float3x3(float3(1.0, 0.0, 0.0), float3(0.0, 1.0, 0.0), float3(turned, 1.0));
    float3 v3 = float3(turned, 0.25);
    float4 v4 = float4(v3.xy, float2(0.5, 1.0));
    float4 wide = float4(float2(s, c), turned);
    float1 one = float1(1.0);
    int2 ints = int2(3, 4);
    return float4(mul(v3, basis) * one.x, v4.w) * 0.5 + wide * 0.5 * (float)ints.x / 4.0;
}

technique Constructors
{
    pass P0
    {
        VertexShader = compile vs_2_0 CtorVS();
        PixelShader = compile ps_2_0 CtorPS();
    }
}
