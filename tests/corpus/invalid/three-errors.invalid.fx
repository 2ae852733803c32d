// An undeclared name, a bad swizzle and a wrong argument count in one pixel shader.
float4x4 WorldViewProjection;

float4 ThreeVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ThreePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float a = Brightness;
    float2 b = texCoord.xq;
    float c = dot(texCoord);
    return float4(a, b, c);
}

technique Three
{
    pass P0
    {
        VertexShader = compile vs_2_0 ThreeVS();
        PixelShader = compile ps_2_0 ThreePS();
    }
}
