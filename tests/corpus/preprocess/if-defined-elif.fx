// #if defined() with #elif and #else; OPENGL is predefined, QUALITY_HIGH is not.
#include "lib/transform.fxh"

#if defined(QUALITY_HIGH)
    #define SAMPLE_SCALE 4.0
#elif defined(OPENGL) && !defined(FORCE_LOW)
    #define SAMPLE_SCALE 2.0
#else
    #define SAMPLE_SCALE 1.0
#endif

#if !defined(SAMPLE_SCALE)
    #error SAMPLE_SCALE should be defined by now
#endif

float4 QualityPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return float4(frac(texCoord * SAMPLE_SCALE), 0.0, 1.0);
}

technique Conditional
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 QualityPS();
    }
}
