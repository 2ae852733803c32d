#if OPENGL
	#define SV_POSITION POSITION
	#define VS_SHADERMODEL vs_3_0
	#define PS_SHADERMODEL ps_3_0
#else
	#define VS_SHADERMODEL vs_4_0_level_9_1
	#define PS_SHADERMODEL ps_4_0_level_9_1
#endif

// A MonoGame sprite effect: SpriteBatch.Begin(effect: sepia) draws each
// sprite with SpriteBatch's own vertex shader and this pixel shader, which
// tones the sprite like an old photograph and darkens its corners.

Texture2D SpriteTexture;

sampler2D SpriteTextureSampler = sampler_state
{
	Texture = <SpriteTexture>;
};

float Vignette = 0.6;

struct VertexShaderOutput
{
	float4 Position : SV_POSITION;
	float4 Color : COLOR0;
	float2 TextureCoordinates : TEXCOORD0;
};

float4 MainPS(VertexShaderOutput input) : COLOR
{
	float4 color = tex2D(SpriteTextureSampler, input.TextureCoordinates) * input.Color;
	float luminance = dot(color.rgb, float3(0.299, 0.587, 0.114));
	float3 sepia = luminance * float3(1.2, 1.0, 0.75);

	float2 fromCentre = input.TextureCoordinates - 0.5;
	float darken = 1 - Vignette * dot(fromCentre, fromCentre) * 2;

	return float4(saturate(sepia * darken), color.a);
}

technique SpriteDrawing
{
	pass P0
	{
		PixelShader = compile PS_SHADERMODEL MainPS();
	}
};
