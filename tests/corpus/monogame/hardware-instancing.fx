// Hardware instancing: a per-instance float4x4 arrives through BLENDWEIGHT and is transposed.
#if OPENGL
    #define SV_POSITION POSITION
    #define VS_SHADERMODEL vs_3_0
    #define PS_SHADERMODEL ps_3_0
#else
    #define VS_SHADERMODEL vs_4_0_level_9_3
    #define PS_SHADERMODEL ps_4_0_level_9_3
#endif

float4x4 ViewProjection;
float3 LightDirection = float3(-0.5, -1.0, -0.25);

struct InstanceInput
{
    float4 Position : POSITION0;
    float3 Normal : NORMAL0;
    float4x4 Transform : BLENDWEIGHT0;
    float4 Color : COLOR1;
};

struct InstanceOutput
{
    float4 Position : SV_POSITION;
    float4 Color : COLOR0;
};

InstanceOutput InstancedVS(InstanceInput input)
{
    InstanceOutput output;
    float4x4 world = transpose(input.Transform);
    float4 worldPosition = mul(input.Position, world);
    float3 worldNormal = normalize(mul(input.Normal, (float3x3)world));
    output.Position = mul(worldPosition, ViewProjection);
    float diffuse = saturate(dot(worldNormal, -normalize(LightDirection)));
    output.Color = float4(input.Color.rgb * (0.2 + 0.8 * diffuse), input.Color.a);
    return output;
}

float4 InstancedPS(InstanceOutput input) : COLOR0
{
    return input.Color;
}

technique Instancing
{
    pass P0
    {
        VertexShader = compile VS_SHADERMODEL InstancedVS();
        PixelShader = compile PS_SHADERMODEL InstancedPS();
    }
}
