// 'LightDirecton' is misspelled; the parameter is 'LightDirection'.
float4x4 WorldViewProjection;
float3 LightDirection = float3(0.0, -1.0, 0.0);

float4 LitVS(float4 position : POSITION0, inout float3 normal : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 LitPS(float3 normal : TEXCOORD0) : COLOR0
{
    float diffuse = saturate(dot(normalize(normal), -LightDirecton));
    return float4(diffuse, diffuse, diffuse, 1.0);
}

technique Lit
{
    pass P0
    {
        VertexShader = compile vs_2_0 LitVS();
        PixelShader = compile ps_2_0 LitPS();
    }
}
