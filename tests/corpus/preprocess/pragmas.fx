// Pragmas that compilers of the time accepted; they must not disturb parsing.
#pragma warning(disable : 3206)
#pragma warning(disable : 3571; error : 3205)
#include "lib/transform.fxh"

float Exponent = 8.0;

float4 PowPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    #pragma warning(push)
    float shine = pow(saturate(texCoord.x), Exponent);
    #pragma warning(pop)
    return float4(shine.xxx, 1.0);
}

technique Pragmas
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 PowPS();
    }
}
