// The conditional operator: nested, right-associative, on scalars and vectors.
float4x4 WorldViewProjection;
float Split = 0.5;

float4 TernaryVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 TernaryPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float band = texCoord.x < 0.25 ? 0.0 : texCoord.x < 0.5 ? 0.33 : texCoord.x < 0.75 ? 0.66 : 1.0;
    float3 side = texCoord.y > Split ? float3(1.0, 0.0, 0.0) : float3(0.0, 0.0, 1.0);
    float2 folded = texCoord > 0.5 ? 1.0 - texCoord : texCoord;
    return float4(side * band + float3(folded, 0.0), (band > 0.5) ? 1.0 : 0.5);
}

technique Ternary
{
    pass P0
    {
        VertexShader = compile vs_2_0 TernaryVS();
        PixelShader = compile ps_2_0 TernaryPS();
    }
}
