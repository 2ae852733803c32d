// #undef and a new definition change what later uses expand to.
#include "lib/transform.fxh"

#define STRENGTH 0.25
static const float FirstStrength = STRENGTH;
#undef STRENGTH
#define STRENGTH 0.75
static const float SecondStrength = STRENGTH;

#ifdef STRENGTH
float4 StrengthPS() : COLOR0
{
    return float4(FirstStrength, SecondStrength, 0.0, 1.0);
}
#endif

technique Redefined
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 StrengthPS();
    }
}
