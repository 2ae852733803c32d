#if OPENGL
	#define SV_POSITION POSITION
	#define VS_SHADERMODEL vs_3_0
	#define PS_SHADERMODEL ps_3_0
#else
	#define VS_SHADERMODEL vs_4_0_level_9_1
	#define PS_SHADERMODEL ps_4_0_level_9_1
#endif

// Textured, diffuse and specular, as a MonoGame 3D tutorial builds it up:
// the game sets World, View, Projection and WorldInverseTranspose from its
// camera, LightDirection from its sun and ViewVector from the camera's
// forward direction.

float4x4 World;
float4x4 View;
float4x4 Projection;
float4x4 WorldInverseTranspose;

float3 LightDirection;
float3 ViewVector;

float4 AmbientColor = float4(1, 1, 1, 1);
float AmbientIntensity = 0.15;
float Shininess = 60;
float SpecularIntensity = 0.8;

texture ModelTexture;
sampler2D textureSampler = sampler_state
{
	Texture = (ModelTexture);
	MagFilter = Linear;
	MinFilter = Linear;
	AddressU = Clamp;
	AddressV = Clamp;
};

struct VertexShaderInput
{
	float4 Position : POSITION0;
	float4 Normal : NORMAL0;
	float2 TextureCoordinate : TEXCOORD0;
};

struct VertexShaderOutput
{
	float4 Position : SV_POSITION;
	float3 Normal : TEXCOORD0;
	float2 TextureCoordinate : TEXCOORD1;
};

VertexShaderOutput MainVS(VertexShaderInput input)
{
	VertexShaderOutput output;

	float4 worldPosition = mul(input.Position, World);
	float4 viewPosition = mul(worldPosition, View);
	output.Position = mul(viewPosition, Projection);

	output.Normal = normalize(mul(input.Normal, WorldInverseTranspose).xyz);
	output.TextureCoordinate = input.TextureCoordinate;
	return output;
}

float4 MainPS(VertexShaderOutput input) : COLOR0
{
	float3 normal = normalize(input.Normal);
	float3 light = normalize(LightDirection);
	float diffuse = saturate(dot(normal, -light));

	// Phong's reflection of the light against the direction the camera looks
	float3 reflection = reflect(light, normal);
	float specular = pow(saturate(dot(reflection, -normalize(ViewVector))), Shininess) * SpecularIntensity;

	float4 texel = tex2D(textureSampler, input.TextureCoordinate);
	float3 color = texel.rgb * (diffuse + AmbientColor.rgb * AmbientIntensity) + specular;
	return float4(saturate(color), 1);
}

technique Specular
{
	pass Pass1
	{
		VertexShader = compile VS_SHADERMODEL MainVS();
		PixelShader = compile PS_SHADERMODEL MainPS();
	}
};
