// D3D10 style: separate Texture2D and SamplerState objects, read with T.Sample(S, uv).
float4x4 WorldViewProjection;

Texture2D DiffuseTexture;
SamplerState LinearWrap
{
    Filter = MIN_MAG_MIP_LINEAR;
    AddressU = Wrap;
    AddressV = Wrap;
};

struct VSOutput
{
    float4 Position : SV_Position;
    float2 TexCoord : TEXCOORD0;
};

VSOutput SampleVS(float4 position : POSITION0, float2 texCoord : TEXCOORD0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.TexCoord = texCoord;
    return output;
}

float4 SamplePS(VSOutput input) : SV_Target
{
    return DiffuseTexture.Sample(LinearWrap, input.TexCoord);
}

technique10 Sampled
{
    pass P0
    {
        VertexShader = compile vs_4_0 SampleVS();
        PixelShader = compile ps_4_0 SamplePS();
    }
}
