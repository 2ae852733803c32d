// #if with arithmetic, comparison and logical operators on macro values.
#include "lib/transform.fxh"

#define LIGHT_COUNT 3
#define SHADER_MODEL 30

#if (LIGHT_COUNT * 2 + 1) > 6 && LIGHT_COUNT % 2 == 1 && SHADER_MODEL >= 20
float4 CountPS() : COLOR0 { return float4(1.0, 0.0, 0.0, 1.0); }
#elif LIGHT_COUNT == 0 || (SHADER_MODEL < 20)
float4 CountPS() : COLOR0 { return float4(0.0, 1.0, 0.0, 1.0); }
#else
float4 CountPS() : COLOR0 { return float4(0.0, 0.0, 1.0, 1.0); }
#endif

technique Arithmetic
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 CountPS();
    }
}
