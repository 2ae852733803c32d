// The header is included twice; its #ifndef guard keeps the second copy empty.
#include "lib/transform.fxh"
#include "lib/transform.fxh"

float4 GuardPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return float4(1.0, texCoord, 1.0);
}

technique Guarded
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 GuardPS();
    }
}
