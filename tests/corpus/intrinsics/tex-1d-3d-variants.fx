// tex1D, tex3D and texCUBE with their lod and proj forms.
float4x4 WorldViewProjection;
texture1D Gradient;
texture3D Noise;
textureCUBE Sky;
sampler1D GradientSampler = sampler_state { Texture = <Gradient>; AddressU = Clamp; };
sampler3D NoiseSampler = sampler_state { Texture = <Noise>; };
samplerCUBE SkySampler = sampler_state { Texture = <Sky>; };

float4 VolumeVS(float4 position : POSITION0, inout float3 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 VolumePS(float3 texCoord : TEXCOORD0) : COLOR0
{
    float4 g = tex1D(GradientSampler, texCoord.x) + tex1Dlod(GradientSampler, float4(texCoord.x, 0.0, 0.0, 1.0));
    float4 n = tex3D(NoiseSampler, texCoord) + tex3Dlod(NoiseSampler, float4(texCoord, 2.0));
    float4 p = tex3Dproj(NoiseSampler, float4(texCoord, 2.0)) + texCUBEproj(SkySampler, float4(texCoord, 1.0));
    float4 gp = tex1Dproj(GradientSampler, float4(texCoord.x, 0.0, 0.0, 2.0));
    return (g + n + p + gp) * 0.125;
}

technique Volume
{
    pass P0
    {
        VertexShader = compile vs_3_0 VolumeVS();
        PixelShader = compile ps_3_0 VolumePS();
    }
}
