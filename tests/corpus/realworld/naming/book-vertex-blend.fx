//=============================================================================
// book-vertex-blend.fx
//
// Skinning in the textbook's notation: each vertex is blended between two
// bones of the gFinalXForms palette (the animation's bone-to-world matrices
// for this frame) by one weight; the second weight is 1 minus the first.
// The C++ side uploads the palette, the camera and the light every frame.
//=============================================================================

uniform extern float4x4 gWorld;
uniform extern float4x4 gWVP;
uniform extern float4x4 gFinalXForms[35];
uniform extern float3   gLightVecW;
uniform extern texture  gTex;

uniform extern float4   gDiffuseMtrl = float4(1.0f, 1.0f, 1.0f, 1.0f);
uniform extern float4   gAmbientMtrl = float4(0.25f, 0.25f, 0.3f, 1.0f);

sampler TexS = sampler_state
{
	Texture = <gTex>;
	MinFilter = Linear;
	MagFilter = Linear;
	MipFilter = Linear;
	AddressU  = WRAP;
	AddressV  = WRAP;
};

struct OutputVS
{
	float4 posH    : POSITION0;
	float4 diffuse : COLOR0;
	float2 tex0    : TEXCOORD0;
};

OutputVS VBlend2VS(float3 posL    : POSITION0,
                   float3 normalL : NORMAL0,
                   float2 tex0    : TEXCOORD0,
                   float  weight0 : BLENDWEIGHT0,
                   int4   boneIndex : BLENDINDICES0)
{
	OutputVS outVS = (OutputVS)0;

	float weight1 = 1.0f - weight0;
	float4x4 bone0 = gFinalXForms[boneIndex[0]];
	float4x4 bone1 = gFinalXForms[boneIndex[1]];

	float4 p = weight0 * mul(float4(posL, 1.0f), bone0) + weight1 * mul(float4(posL, 1.0f), bone1);
	p.w = 1.0f;
	float3 n = weight0 * mul(float4(normalL, 0.0f), bone0).xyz + weight1 * mul(float4(normalL, 0.0f), bone1).xyz;

	float3 normalW = normalize(mul(float4(n, 0.0f), gWorld).xyz);
	float  s = max(dot(-normalize(gLightVecW), normalW), 0.0f);

	outVS.posH    = mul(p, gWVP);
	outVS.diffuse = float4(gAmbientMtrl.rgb + s * gDiffuseMtrl.rgb, gDiffuseMtrl.a);
	outVS.tex0    = tex0;
	return outVS;
}

float4 VBlend2PS(float4 diffuse : COLOR0, float2 tex0 : TEXCOORD0) : COLOR
{
	return tex2D(TexS, tex0) * diffuse;
}

technique VBlend2Tech
{
	pass P0
	{
		vertexShader = compile vs_2_0 VBlend2VS();
		pixelShader  = compile ps_2_0 VBlend2PS();
	}
}
