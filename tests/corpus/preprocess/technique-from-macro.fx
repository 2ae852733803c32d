// Whole techniques produced by a function-like macro spanning several lines.
#include "lib/transform.fxh"

#define SOLID_TECHNIQUE(name, vs, ps)              \
    technique name                                 \
    {                                              \
        pass P0                                    \
        {                                          \
            VertexShader = compile vs_2_0 vs();    \
            PixelShader = compile ps_2_0 ps();     \
        }                                          \
    }

float4 RedPS() : COLOR0 { return float4(1.0, 0.0, 0.0, 1.0); }
float4 GreenPS() : COLOR0 { return float4(0.0, 1.0, 0.0, 1.0); }

SOLID_TECHNIQUE(Red, TransformVS, RedPS)
SOLID_TECHNIQUE(Green, TransformVS, GreenPS)
