// The include name comes from a macro.
#define TRANSFORM_HEADER "lib/transform.fxh"
#include TRANSFORM_HEADER

float4 MacroNamePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return float4(texCoord.x, texCoord.x, texCoord.y, 1.0);
}

technique MacroName
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 MacroNamePS();
    }
}
