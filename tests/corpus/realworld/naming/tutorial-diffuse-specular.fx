// -------------------------------------------------------------
// tutorial-diffuse-specular.fx
//
// Lesson 4 of an old shader-programming tutorial series: a
// metal-like surface, with a diffuse term, a tight highlight and
// a broad sheen from one directional light. The series names
// matrices matXxx and vectors vecXxx; the application sets them
// with SetMatrix / SetVector before each draw.
// -------------------------------------------------------------

float4x4 matWorldViewProj;
float4x4 matWorld;
float4 vecLightDir;     // towards the light, world space
float4 vecEye;          // the camera, world space

float4 MetalColor = { 0.75f, 0.55f, 0.25f, 1.0f };
float4 SheenColor = { 0.35f, 0.3f, 0.25f, 1.0f };

struct VS_OUTPUT
{
    float4 Pos     : POSITION;
    float3 Normal  : TEXCOORD0;
    float3 ToEye   : TEXCOORD1;
};

VS_OUTPUT VS_Metal(float4 Pos : POSITION, float3 Normal : NORMAL)
{
    VS_OUTPUT Out;
    float3 WorldPos = mul(Pos, matWorld).xyz;
    Out.Pos    = mul(Pos, matWorldViewProj);
    Out.Normal = mul(Normal, (float3x3)matWorld);
    Out.ToEye  = vecEye.xyz - WorldPos;
    return Out;
}

float4 PS_Metal(VS_OUTPUT In) : COLOR
{
    float3 N = normalize(In.Normal);
    float3 L = normalize(vecLightDir.xyz);
    float3 H = normalize(L + normalize(In.ToEye));

    float NdotL = dot(N, L);
    float NdotH = saturate(dot(N, H));
    float Facing = step(0, NdotL);      // nothing shines on the far side

    float3 Diffuse = MetalColor.rgb * saturate(NdotL) * 0.6f;
    float3 Highlight = MetalColor.rgb * pow(NdotH, 60) * 1.5f * Facing;
    float3 Sheen = SheenColor.rgb * pow(NdotH, 6) * Facing;

    return float4(Diffuse + Highlight + Sheen + MetalColor.rgb * 0.08f, 1);
}

technique Metal
{
    pass P0
    {
        VertexShader = compile vs_1_1 VS_Metal();
        PixelShader  = compile ps_2_0 PS_Metal();
    }
}
