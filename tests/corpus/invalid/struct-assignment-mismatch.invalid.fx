// Returning a float4 from a function declared to return a struct.
float4x4 WorldViewProjection;

struct VSOutput
{
    float4 Position : POSITION0;
    float4 Color : COLOR0;
};

VSOutput WrongVS(float4 position : POSITION0)
{
    return mul(position, WorldViewProjection);
}

float4 WrongPS(float4 color : COLOR0) : COLOR0
{
    return color;
}

technique Wrong
{
    pass P0
    {
        VertexShader = compile vs_2_0 WrongVS();
        PixelShader = compile ps_2_0 WrongPS();
    }
}
