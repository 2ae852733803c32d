// Semantics on globals (SAS names), struct fields, parameters, out parameters and returns.
float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4x4 World : WORLD;
float3 CameraPosition : CAMERAPOSITION;
float Time : TIME;

void SemanticVS(float4 position : POSITION0,
                float3 normal : NORMAL0,
                float4 color : COLOR0,
                out float4 outPosition : POSITION0,
                out float4 outColor : COLOR0,
                out float3 outNormal : TEXCOORD0,
                out float3 outView : TEXCOORD1)
{
    outPosition = mul(position, WorldViewProjection);
    outColor = color;
    outNormal = mul(normal, (float3x3)World);
    outView = CameraPosition - mul(position, World).xyz;
}

float4 SemanticPS(float4 color : COLOR0, float3 normal : TEXCOORD0,
                  float3 view : TEXCOORD1) : COLOR0
{
    float rim = 1.0 - saturate(dot(normalize(normal), normalize(view)));
    return color * (0.75 + 0.25 * sin(Time)) + rim;
}

technique Semantics
{
    pass P0
    {
        VertexShader = compile vs_2_0 SemanticVS();
        PixelShader = compile ps_2_0 SemanticPS();
    }
}
