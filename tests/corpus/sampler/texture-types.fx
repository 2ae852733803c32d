// texture, texture1D, texture2D, texture3D and textureCUBE, each read through its sampler.
float4x4 WorldViewProjection;

texture Generic;
texture1D Ramp;
texture2D Albedo;
texture3D Volume;
textureCUBE Environment;

sampler GenericSampler = sampler_state { Texture = <Generic>; };
sampler1D RampSampler = sampler_state { Texture = <Ramp>; AddressU = Clamp; };
sampler2D AlbedoSampler = sampler_state { Texture = <Albedo>; };
sampler3D VolumeSampler = sampler_state { Texture = <Volume>; AddressW = Wrap; };
samplerCUBE EnvironmentSampler = sampler_state { Texture = <Environment>; };

struct VSOutput
{
    float4 Position : POSITION0;
    float3 TexCoord : TEXCOORD0;
};

VSOutput TextureVS(float4 position : POSITION0, float3 texCoord : TEXCOORD0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.TexCoord = texCoord;
    return output;
}

float4 TexturePS(float3 texCoord : TEXCOORD0) : COLOR0
{
    float4 albedo = tex2D(AlbedoSampler, texCoord.xy) * tex2D(GenericSampler, texCoord.yx);
    float4 ramp = tex1D(RampSampler, texCoord.z);
    float4 volume = tex3D(VolumeSampler, texCoord);
    float4 reflection = texCUBE(EnvironmentSampler, normalize(texCoord * 2.0 - 1.0));
    return albedo * ramp + volume * 0.25 + reflection * 0.25;
}

technique Textures
{
    pass P0
    {
        VertexShader = compile vs_2_0 TextureVS();
        PixelShader = compile ps_2_0 TexturePS();
    }
}
