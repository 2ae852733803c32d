// if, if/else, else-if chains, a dangling else and a block-less body.
float4x4 WorldViewProjection;
int Mode = 1;

float4 IfVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 IfPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = float4(0.0, 0.0, 0.0, 1.0);
    if (Mode == 0)
    {
        color.r = 1.0;
    }
    else if (Mode == 1)
    {
        color.g = texCoord.x;
    }
    else
    {
        color.b = texCoord.y;
    }

    if (texCoord.x > 0.5)
        if (texCoord.y > 0.5)
            color.rgb *= 0.5;
        else
            color.rgb *= 0.75;

    if (color.g > 0.9) color.a = 0.5;
    return color;
}

technique Branches
{
    pass P0
    {
        VertexShader = compile vs_3_0 IfVS();
        PixelShader = compile ps_3_0 IfPS();
    }
}
