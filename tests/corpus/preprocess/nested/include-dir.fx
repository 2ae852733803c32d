// There is no lib/ next to this file: the header is found through the include directory
// (the preprocess folder of the corpus).
#include "lib/transform.fxh"

float4 Solid = float4(0.2, 0.4, 0.8, 1.0);

float4 SolidPS() : COLOR0
{
    return Solid;
}

technique FromIncludeDir
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 SolidPS();
    }
}
