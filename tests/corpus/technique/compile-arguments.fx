// Compile-time uniform arguments: one entry point, several specialisations.
float4x4 WorldViewProjection;
float3 LightDirection = float3(0.0, -1.0, 0.0);

struct VSOutput
{
    float4 Position : POSITION0;
    float4 Color : COLOR0;
};

VSOutput LitVS(float4 position : POSITION0, float3 normal : NORMAL0, uniform bool lit)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    float shade = lit ? saturate(dot(normal, -LightDirection)) : 1.0;
    output.Color = float4(shade, shade, shade, 1.0);
    return output;
}

float4 TonePS(float4 color : COLOR0, uniform int levels, uniform float gain) : COLOR0
{
    return float4(floor(color.rgb * levels) / levels * gain, color.a);
}

technique Unlit
{
    pass P0
    {
        VertexShader = compile vs_2_0 LitVS(false);
        PixelShader = compile ps_2_0 TonePS(256, 1.0);
    }
}

technique Toon
{
    pass P0
    {
        VertexShader = compile vs_2_0 LitVS(true);
        PixelShader = compile ps_2_0 TonePS(3, 1.2);
    }
}
