#if OPENGL
	#define SV_POSITION POSITION
	#define VS_SHADERMODEL vs_3_0
	#define PS_SHADERMODEL ps_3_0
#else
	#define VS_SHADERMODEL vs_4_0_level_9_1
	#define PS_SHADERMODEL ps_4_0_level_9_1
#endif

// The MonoGame "Effect" template grown by one step: the game passes one
// WorldViewProjection matrix and the model's Texture; the vertex colour
// (white where the model has none) tints it, and a fake light from the
// view direction keeps the shape readable.

matrix WorldViewProjection;

Texture2D Texture;
sampler2D TextureSampler = sampler_state
{
	Texture = <Texture>;
	MinFilter = Linear;
	MagFilter = Linear;
	MipFilter = Linear;
	AddressU = Wrap;
	AddressV = Wrap;
};

struct VertexShaderInput
{
	float4 Position : POSITION0;
	float3 Normal : NORMAL0;
	float4 Color : COLOR0;
	float2 TextureCoordinates : TEXCOORD0;
};

struct VertexShaderOutput
{
	float4 Position : SV_POSITION;
	float4 Color : COLOR0;
	float2 TextureCoordinates : TEXCOORD0;
};

VertexShaderOutput MainVS(in VertexShaderInput input)
{
	VertexShaderOutput output = (VertexShaderOutput)0;

	output.Position = mul(input.Position, WorldViewProjection);
	// Normals facing the camera end with a small clip-space z: brighter.
	float3 clipNormal = normalize(mul(float4(input.Normal, 0), WorldViewProjection).xyz);
	float shade = 0.45 + 0.55 * saturate(-clipNormal.z);
	output.Color = float4(input.Color.rgb * shade, input.Color.a);
	output.TextureCoordinates = input.TextureCoordinates;

	return output;
}

float4 MainPS(VertexShaderOutput input) : COLOR
{
	return tex2D(TextureSampler, input.TextureCoordinates) * input.Color;
}

technique BasicColorDrawing
{
	pass P0
	{
		VertexShader = compile VS_SHADERMODEL MainVS();
		PixelShader = compile PS_SHADERMODEL MainPS();
	}
};
