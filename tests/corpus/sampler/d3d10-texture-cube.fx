// TextureCube with a SamplerState, sampled by a reflected direction.
float4x4 World;
float4x4 ViewProjection;
float3 EyePosition;

TextureCube Environment;
SamplerState CubeSampler
{
    Filter = MIN_MAG_LINEAR_MIP_POINT;
    AddressU = Clamp;
    AddressV = Clamp;
    AddressW = Clamp;
};

struct VSOutput
{
    float4 Position : SV_Position;
    float3 Normal : TEXCOORD0;
    float3 WorldPosition : TEXCOORD1;
};

VSOutput CubeVS(float4 position : POSITION0, float3 normal : NORMAL0)
{
    VSOutput output;
    float4 world = mul(position, World);
    output.Position = mul(world, ViewProjection);
    output.Normal = mul(normal, (float3x3)World);
    output.WorldPosition = world.xyz;
    return output;
}

float4 CubePS(VSOutput input) : SV_Target
{
    float3 view = normalize(input.WorldPosition - EyePosition);
    float3 direction = reflect(view, normalize(input.Normal));
    return Environment.Sample(CubeSampler, direction);
}

technique10 Cube
{
    pass P0
    {
        VertexShader = compile vs_4_0 CubeVS();
        PixelShader = compile ps_4_0 CubePS();
    }
}
