// Chained assignment is right-associative and yields the assigned value.
float4x4 WorldViewProjection;

float4 ChainVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ChainPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float r, g, b;
    r = g = b = texCoord.x;
    float4 color;
    color.a = (color.rgb = float3(r, g, b * texCoord.y)).g;
    return color;
}

technique Chain
{
    pass P0
    {
        VertexShader = compile vs_2_0 ChainVS();
        PixelShader = compile ps_2_0 ChainPS();
    }
}
