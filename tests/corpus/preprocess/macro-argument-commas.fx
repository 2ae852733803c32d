// Commas inside parentheses belong to one macro argument; an empty-argument macro.
#include "lib/transform.fxh"

#define MAX3(a, b, c) max(a, max(b, c))
#define WHITE() float4(1.0, 1.0, 1.0, 1.0)

float4 Max3PS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float m = MAX3(texCoord.x, min(texCoord.y, 0.5), dot(texCoord, float2(0.5, 0.5)));
    return WHITE() * m;
}

technique Commas
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 Max3PS();
    }
}
