// in / out / inout / uniform parameters, a default argument and a prototype before the body.
float4x4 WorldViewProjection;
float4 BaseColor = float4(0.9, 0.7, 0.5, 1.0);

void Split(in float4 color, out float3 rgb, out float alpha);

void Darken(inout float3 rgb, float amount)
{
    rgb *= 1.0 - amount;
}

void Split(in float4 color, out float3 rgb, out float alpha)
{
    rgb = color.rgb;
    alpha = color.a;
}

float Tone(float x, float exponent = 2.0)
{
    return pow(saturate(x), exponent);
}

float4 ModifierVS(in float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ModifierPS(float2 texCoord : TEXCOORD0, uniform float darkening) : COLOR0
{
    float3 rgb;
    float alpha;
    Split(BaseColor, rgb, alpha);
    Darken(rgb, darkening * Tone(texCoord.x));
    return float4(rgb * Tone(texCoord.y, 0.5), alpha);
}

technique Modifiers
{
    pass P0
    {
        VertexShader = compile vs_2_0 ModifierVS();
        PixelShader = compile ps_2_0 ModifierPS(0.3);
    }
}
