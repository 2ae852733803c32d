//-----------------------------------------------------------------------------
// xna-instanced-blendweight.fx
//
// Hardware instancing the XNA 4.0 way: the game binds a second vertex buffer
// with one world matrix per copy (VertexElementUsage.BlendWeight, indices
// 0-3, with an instance step rate of 1) and calls DrawInstancedPrimitives,
// so the vertex shader reads each copy's matrix as a float4x4 input. The
// matrix arrives column by column from the buffer, hence the transpose.
// No World parameter: every copy's world is in the stream.
//-----------------------------------------------------------------------------

float4x4 View;
float4x4 Projection;

float3 LightDirection;
float3 DiffuseLight = 1.1;
float3 AmbientLight = 0.3;

texture Texture;
sampler Sampler = sampler_state
{
    Texture = (Texture);
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
};


struct VertexShaderInput
{
    float4 Position : POSITION0;
    float3 Normal : NORMAL0;
    float2 TextureCoordinate : TEXCOORD0;
};

struct VertexShaderOutput
{
    float4 Position : POSITION0;
    float4 Color : COLOR0;
    float2 TextureCoordinate : TEXCOORD0;
};


VertexShaderOutput InstancedVS(VertexShaderInput input, float4x4 instanceTransform : BLENDWEIGHT)
{
    VertexShaderOutput output;

    float4x4 world = transpose(instanceTransform);
    float4 worldPosition = mul(input.Position, world);
    output.Position = mul(mul(worldPosition, View), Projection);

    float3 worldNormal = normalize(mul(input.Normal, (float3x3)world));
    float light = max(-dot(worldNormal, normalize(LightDirection)), 0);
    output.Color = float4(saturate(AmbientLight + light * DiffuseLight), 1);
    output.TextureCoordinate = input.TextureCoordinate;

    return output;
}


float4 InstancedPS(VertexShaderOutput input) : COLOR0
{
    return tex2D(Sampler, input.TextureCoordinate) * input.Color;
}


technique HardwareInstancing
{
    pass Pass1
    {
        VertexShader = compile vs_3_0 InstancedVS();
        PixelShader = compile ps_3_0 InstancedPS();
    }
}
