//-----------------------------------------------------------------------------
// xna-skinned-bones.fx
//
// A skinned character in the shape of XNA's SkinnedModel sample: the model
// processor stores up to four bone indices and weights per vertex, the game
// uploads the animation's bone matrices to Bones each frame, and View and
// Projection from its camera. The character is lit by two directional
// lights, a warm key and a cool fill, with a rim to lift the silhouette;
// the game points both lights.
//-----------------------------------------------------------------------------

#define MaxBones 59

float4x4 Bones[MaxBones];
float4x4 View;
float4x4 Projection;
float3 CameraPosition;

float3 Light1Direction;
float3 Light1Color = float3(1.0, 0.85, 0.7);
float3 Light2Direction;
float3 Light2Color = float3(0.25, 0.35, 0.6);
float3 AmbientColor = 0.15;

texture Texture;
sampler Sampler = sampler_state
{
    Texture = (Texture);
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
};


struct VS_INPUT
{
    float4 Position : POSITION0;
    float3 Normal : NORMAL0;
    float2 TexCoord : TEXCOORD0;
    int4 BoneIndices : BLENDINDICES0;
    float4 BoneWeights : BLENDWEIGHT0;
};

struct VS_OUTPUT
{
    float4 Position : POSITION0;
    float3 Normal : TEXCOORD0;
    float2 TexCoord : TEXCOORD1;
    float3 ToCamera : TEXCOORD2;
};


VS_OUTPUT VertexShaderFunction(VS_INPUT input)
{
    VS_OUTPUT output;

    // The weighted sum of the four bone matrices this vertex follows.
    float4x4 skinTransform = 0;
    skinTransform += Bones[input.BoneIndices.x] * input.BoneWeights.x;
    skinTransform += Bones[input.BoneIndices.y] * input.BoneWeights.y;
    skinTransform += Bones[input.BoneIndices.z] * input.BoneWeights.z;
    skinTransform += Bones[input.BoneIndices.w] * input.BoneWeights.w;

    float4 position = mul(input.Position, skinTransform);
    output.Position = mul(mul(position, View), Projection);
    output.Normal = normalize(mul(input.Normal, (float3x3)skinTransform));
    output.TexCoord = input.TexCoord;
    output.ToCamera = CameraPosition - position.xyz;

    return output;
}


float4 PixelShaderFunction(VS_OUTPUT input) : COLOR0
{
    float3 normal = normalize(input.Normal);
    float3 light1 = max(-dot(normal, normalize(Light1Direction)), 0) * Light1Color;
    float3 light2 = max(-dot(normal, normalize(Light2Direction)), 0) * Light2Color;
    float rim = pow(1 - saturate(dot(normal, normalize(input.ToCamera))), 4) * 0.5;

    float4 color = tex2D(Sampler, input.TexCoord);
    color.rgb *= AmbientColor + light1 + light2;
    color.rgb += rim;
    return color;
}


technique SkinnedModelTechnique
{
    pass SkinnedModelPass
    {
        VertexShader = compile vs_2_0 VertexShaderFunction();
        PixelShader = compile ps_2_0 PixelShaderFunction();
    }
}
