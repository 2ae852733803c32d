// [branch] and [flatten] on if statements.
float4x4 WorldViewProjection;
bool UseDetail = true;

float4 BranchVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 BranchPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = float4(texCoord, 0.5, 1.0);
    [branch]
    if (UseDetail)
    {
        color.rgb *= 0.5 + 0.5 * sin(texCoord.x * 40.0);
    }
    [flatten]
    if (texCoord.y > 0.5)
        color.a = 0.5;
    else
        color.a = 1.0;
    return color;
}

technique BranchAttributes
{
    pass P0
    {
        VertexShader = compile vs_3_0 BranchVS();
        PixelShader = compile ps_3_0 BranchPS();
    }
}
