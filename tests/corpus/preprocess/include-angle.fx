// Angle-bracket includes are searched like quoted ones.
#include <lib/transform.fxh>

float4 AnglePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return float4(texCoord.yx, 0.5, 1.0);
}

technique Angle
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 AnglePS();
    }
}
