// XNA projects wrote include paths with Windows separators.
#include "lib\transform.fxh"

float4 BackslashPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return float4(texCoord, 1.0, 1.0);
}

technique Backslash
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 BackslashPS();
    }
}
