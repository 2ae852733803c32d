// Environment mapping: texCUBE of a reflected view vector, with a Fresnel term.
float4x4 World;
float4x4 ViewProjection;
float3 EyePosition;
float FresnelPower = 5.0;
textureCUBE Environment;
samplerCUBE EnvironmentSampler = sampler_state
{
    Texture = <Environment>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
    AddressW = Clamp;
};

struct VSOutput
{
    float4 Position : POSITION0;
    float3 Normal : TEXCOORD0;
    float3 ToEye : TEXCOORD1;
};

VSOutput EnvVS(float4 position : POSITION0, float3 normal : NORMAL0)
{
    VSOutput output;
    float4 world = mul(position, World);
    output.Position = mul(world, ViewProjection);
    output.Normal = mul(normal, (float3x3)World);
    output.ToEye = EyePosition - world.xyz;
    return output;
}

float4 EnvPS(float3 normal : TEXCOORD0, float3 toEye : TEXCOORD1) : COLOR0
{
    float3 n = normalize(normal);
    float3 v = normalize(toEye);
    float3 r = reflect(-v, n);
    float fresnel = pow(1.0 - saturate(dot(n, v)), FresnelPower);
    float4 env = texCUBE(EnvironmentSampler, r);
    float4 blurred = texCUBElod(EnvironmentSampler, float4(r, 4.0));
    float4 biased = texCUBEbias(EnvironmentSampler, float4(r, 1.0));
    return lerp(blurred, env, fresnel) * 0.75 + biased * 0.25;
}

technique Environment
{
    pass P0
    {
        VertexShader = compile vs_3_0 EnvVS();
        PixelShader = compile ps_3_0 EnvPS();
    }
}
