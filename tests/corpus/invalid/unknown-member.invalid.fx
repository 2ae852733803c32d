// 'Colour' is not a member of VSOutput (the member is 'Color').
float4x4 WorldViewProjection;

struct VSOutput
{
    float4 Position : POSITION0;
    float4 Color : COLOR0;
};

VSOutput MemberVS(float4 position : POSITION0, float4 color : COLOR0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.Colour = color;
    return output;
}

float4 MemberPS(float4 color : COLOR0) : COLOR0
{
    return color;
}

technique Member
{
    pass P0
    {
        VertexShader = compile vs_2_0 MemberVS();
        PixelShader = compile ps_2_0 MemberPS();
    }
}
