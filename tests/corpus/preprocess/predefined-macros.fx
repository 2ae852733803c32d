// The macros fxcompat predefines, and __LINE__ as a value.
#include "lib/transform.fxh"

#if !(FXCOMPAT && OPENGL && GLSL && MGFX)
    #error every predefined macro should be 1
#endif

static const float SourceLine = __LINE__;

float4 LinePS() : COLOR0
{
    return float4(SourceLine / 100.0, 0.0, 0.0, 1.0);
}

technique Predefined
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 LinePS();
    }
}
