// '#' makes an annotation string from a macro argument; '##' builds parameter names.
#include "lib/transform.fxh"

#define UI_LABEL(text) < string UIName = #text; >
#define DECLARE_LIGHT(n)     \
    float3 LightDirection##n UI_LABEL(Light n direction); \
    float4 LightColor##n UI_LABEL(Light n colour);

DECLARE_LIGHT(0)
DECLARE_LIGHT(1)

float4 TwoLightsPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float3 normal = normalize(float3(texCoord * 2.0 - 1.0, 1.0));
    float3 color = LightColor0.rgb * saturate(dot(normal, -LightDirection0))
                 + LightColor1.rgb * saturate(dot(normal, -LightDirection1));
    return float4(color, 1.0);
}

technique StringizePaste
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 TwoLightsPS();
    }
}
