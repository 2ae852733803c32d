//=============================================================================
// book-phong-directional.fx
//
// Per-pixel Phong lighting under one directional light, in the notation of
// a well-known DirectX 9 textbook's samples: every global is "uniform extern"
// and named gSomethingW for world-space vectors, gXxxMtrl/gXxxLight for the
// material and light colours. The sample's C++ side sets them all.
//=============================================================================

uniform extern float4x4 gWorld;
uniform extern float4x4 gWorldInvTrans;
uniform extern float4x4 gWVP;
uniform extern float3   gEyePosW;

uniform extern float3   gLightVecW;
uniform extern float4   gAmbientMtrl;
uniform extern float4   gAmbientLight;
uniform extern float4   gDiffuseMtrl;
uniform extern float4   gDiffuseLight;
uniform extern float4   gSpecularMtrl;
uniform extern float4   gSpecularLight;
uniform extern float    gSpecularPower;

uniform extern texture  gTex;

sampler TexS = sampler_state
{
	Texture = <gTex>;
	MinFilter = Anisotropic;
	MagFilter = Linear;
	MipFilter = Linear;
	MaxAnisotropy = 8;
	AddressU  = WRAP;
	AddressV  = WRAP;
};

struct OutputVS
{
	float4 posH    : POSITION0;
	float3 normalW : TEXCOORD0;
	float3 toEyeW  : TEXCOORD1;
	float2 tex0    : TEXCOORD2;
};

OutputVS PhongVS(float3 posL : POSITION0, float3 normalL : NORMAL0, float2 tex0 : TEXCOORD0)
{
	OutputVS outVS = (OutputVS)0;

	// Normals go to world space by the inverse transpose (w = 0: no translation).
	outVS.normalW = mul(float4(normalL, 0.0f), gWorldInvTrans).xyz;

	float3 posW  = mul(float4(posL, 1.0f), gWorld).xyz;
	outVS.toEyeW = gEyePosW - posW;
	outVS.posH   = mul(float4(posL, 1.0f), gWVP);
	outVS.tex0   = tex0;

	return outVS;
}

float4 PhongPS(float3 normalW : TEXCOORD0, float3 toEyeW : TEXCOORD1, float2 tex0 : TEXCOORD2) : COLOR
{
	float3 n = normalize(normalW);
	float3 v = normalize(toEyeW);

	// gLightVecW is where the light travels; the lighting wants the way back to it.
	float3 l = -normalize(gLightVecW);

	float  lambert = max(dot(l, n), 0.0f);
	float  phong   = pow(max(dot(reflect(-l, n), v), 0.0f), gSpecularPower);

	float4 texColor = tex2D(TexS, tex0);
	float3 lit = (gAmbientMtrl * gAmbientLight).rgb + lambert * (gDiffuseMtrl * gDiffuseLight).rgb;
	float3 color = lit * texColor.rgb + phong * (gSpecularMtrl * gSpecularLight).rgb;

	return float4(color, gDiffuseMtrl.a * texColor.a);
}

technique PhongTech
{
	pass P0
	{
		vertexShader = compile vs_2_0 PhongVS();
		pixelShader  = compile ps_2_0 PhongPS();
	}
}
