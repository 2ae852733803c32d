// Function-like macros, with arguments that are expressions and a nested call.
#include "lib/transform.fxh"

#define SCALE_BIAS(x, scale, bias) ((x) * (scale) + (bias))
#define TO_SIGNED(x) SCALE_BIAS(x, 2.0, -1.0)
#define SQUARE(x) ((x) * (x))

float4 MacroPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float2 centred = TO_SIGNED(texCoord);
    float falloff = 1.0 - saturate(SQUARE(centred.x) + SQUARE(centred.y));
    return float4(SCALE_BIAS(centred, 0.5, 0.5), falloff, 1.0);
}

technique FunctionMacros
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 MacroPS();
    }
}
