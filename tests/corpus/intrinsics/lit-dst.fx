// The DX9 lighting helpers lit() and dst(), as pre-SM3 lighting code used them.
float4x4 WorldViewProjection;
float3 LightDirection = float3(0.0, -1.0, 0.0);
float3 EyeDirection = float3(0.0, 0.0, -1.0);
float SpecularPower = 32.0;
float4 Attenuation = float4(1.0, 0.1, 0.01, 0.0);

float4 LitVS(float4 position : POSITION0, inout float3 normal : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 LitPS(float3 normal : TEXCOORD0) : COLOR0
{
    float3 n = normalize(normal);
    float3 h = normalize(-LightDirection - EyeDirection);
    float4 coefficients = lit(dot(n, -LightDirection), dot(n, h), SpecularPower);
    float4 distanceVector = dst(float4(4.0, 4.0, 4.0, 4.0), float4(0.5, 0.5, 0.5, 0.5));
    float falloff = 1.0 / dot(distanceVector, Attenuation);
    return float4((coefficients.y + coefficients.z) * falloff * float3(1.0, 1.0, 1.0), 1.0);
}

technique Lit
{
    pass P0
    {
        VertexShader = compile vs_2_0 LitVS();
        PixelShader = compile ps_2_0 LitPS();
    }
}
