// SM4 interpolation modifiers on the fields of the vertex output struct.
float4x4 WorldViewProjection;

struct VSOutput
{
    float4 Position : SV_Position;
    linear float2 TexCoord : TEXCOORD0;
    centroid float2 LightmapCoord : TEXCOORD1;
    nointerpolation float4 FlatColor : COLOR0;
    noperspective float2 ScreenCoord : TEXCOORD2;
};

VSOutput InterpVS(float4 position : POSITION0, float2 texCoord : TEXCOORD0,
                  float2 lightmap : TEXCOORD1, float4 color : COLOR0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.TexCoord = texCoord;
    output.LightmapCoord = lightmap;
    output.FlatColor = color;
    output.ScreenCoord = output.Position.xy / output.Position.w;
    return output;
}

float4 InterpPS(VSOutput input) : SV_Target
{
    float2 mixed = input.TexCoord * input.LightmapCoord + input.ScreenCoord * 0.1;
    return input.FlatColor * float4(mixed, 1.0, 1.0);
}

technique Interpolation
{
    pass P0
    {
        VertexShader = compile vs_4_0 InterpVS();
        PixelShader = compile ps_4_0 InterpPS();
    }
}
