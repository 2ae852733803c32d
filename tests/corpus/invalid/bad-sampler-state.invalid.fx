// A misspelled sampler field ('MinFiltre') and an unknown address mode ('Repeat').
float4x4 WorldViewProjection;
texture2D Diffuse;

sampler2D DiffuseSampler = sampler_state
{
    Texture = <Diffuse>;
    MinFiltre = Linear;
    AddressU = Repeat;
};

float4 SampleVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 SamplePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return tex2D(DiffuseSampler, texCoord);
}

technique BadSampler
{
    pass P0
    {
        VertexShader = compile vs_2_0 SampleVS();
        PixelShader = compile ps_2_0 SamplePS();
    }
}
