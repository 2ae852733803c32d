// Empty statements and empty blocks are allowed anywhere a statement is.
float4x4 WorldViewProjection;;

float4 EmptyVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    ;
    return mul(position, WorldViewProjection);;
}

float4 EmptyPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = float4(texCoord, 1.0, 1.0);
    {}
    if (color.r > 2.0) ; else { }
    for (int i = 0; i < 1; i++) {}
    return color;
}

technique Empty
{
    pass P0
    {
        VertexShader = compile vs_3_0 EmptyVS();
        PixelShader = compile ps_3_0 EmptyPS();
    }
}
