// #ifdef / #ifndef / #else, nested, selecting one of two pixel shaders.
#include "lib/transform.fxh"

#define USE_CHECKER

#ifdef USE_CHECKER
    #ifndef CHECKER_SIZE
        #define CHECKER_SIZE 8.0
    #endif
float4 PatternPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float2 cell = floor(texCoord * CHECKER_SIZE);
    float on = fmod(cell.x + cell.y, 2.0);
    return float4(on, on, on, 1.0);
}
#else
float4 PatternPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return float4(texCoord, 0.0, 1.0);
}
#endif

technique Pattern
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 PatternPS();
    }
}
