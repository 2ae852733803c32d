// HLSL has no recursion: a function that calls itself is an error.
float4x4 WorldViewProjection;

float Fold(float x, int depth)
{
    if (depth <= 0)
        return x;
    return Fold(frac(x * 2.0), depth - 1);
}

float4 RecurseVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 RecursePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float f = Fold(texCoord.x, 4);
    return float4(f, f, f, 1.0);
}

technique Recurse
{
    pass P0
    {
        VertexShader = compile vs_3_0 RecurseVS();
        PixelShader = compile ps_3_0 RecursePS();
    }
}
