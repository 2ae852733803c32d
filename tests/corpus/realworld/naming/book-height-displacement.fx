//=============================================================================
// book-height-displacement.fx
//
// Displacement mapping in the textbook's notation: the vertex shader reads
// the height map (vertex texture fetch, vs_3_0) and pushes each vertex out
// along its normal; the pixel shader shades by height, from deep water blue
// through sand and grass to snow, lit by gLightVecW.
//=============================================================================

uniform extern float4x4 gWorld;
uniform extern float4x4 gWVP;
uniform extern float3   gLightVecW;
uniform extern texture  gHeightMap;

uniform extern float    gDisplaceScale = 0.25f;

sampler HeightS = sampler_state
{
	Texture = <gHeightMap>;
	MinFilter = Point;
	MagFilter = Point;
	MipFilter = None;
	AddressU  = WRAP;
	AddressV  = CLAMP;
};

struct OutputVS
{
	float4 posH    : POSITION0;
	float3 normalW : TEXCOORD0;
	float  height  : TEXCOORD1;
};

OutputVS DisplaceVS(float3 posL : POSITION0, float3 normalL : NORMAL0, float2 tex0 : TEXCOORD0)
{
	OutputVS outVS = (OutputVS)0;

	// Vertex shaders have no derivatives: sample the top mip level explicitly.
	float h = tex2Dlod(HeightS, float4(tex0, 0.0f, 0.0f)).r;
	float3 displaced = posL + normalL * h * gDisplaceScale;

	outVS.posH    = mul(float4(displaced, 1.0f), gWVP);
	outVS.normalW = mul(float4(normalL, 0.0f), gWorld).xyz;
	outVS.height  = h;
	return outVS;
}

float4 DisplacePS(float3 normalW : TEXCOORD0, float height : TEXCOORD1) : COLOR
{
	float3 deep  = float3(0.05f, 0.15f, 0.45f);
	float3 sand  = float3(0.80f, 0.72f, 0.50f);
	float3 grass = float3(0.25f, 0.55f, 0.20f);
	float3 snow  = float3(0.95f, 0.95f, 0.97f);

	float3 ground = lerp(deep, sand, saturate(height * 4.0f));
	ground = lerp(ground, grass, saturate(height * 4.0f - 1.0f));
	ground = lerp(ground, snow, saturate(height * 4.0f - 2.5f));

	float s = max(dot(-normalize(gLightVecW), normalize(normalW)), 0.0f);
	return float4(ground * (0.3f + 0.7f * s), 1.0f);
}

technique DisplacementTech
{
	pass P0
	{
		vertexShader = compile vs_3_0 DisplaceVS();
		pixelShader  = compile ps_3_0 DisplacePS();
	}
}
