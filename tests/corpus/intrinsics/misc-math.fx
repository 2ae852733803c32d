// D3DCOLORtoUBYTE4 in a vertex shader (as skinning code reads packed colours) and a
// frac(sin(dot())) hash in a pixel shader.
float4x4 WorldViewProjection;
float4 PackedColor = float4(0.25, 0.5, 0.75, 1.0);

float4 MiscVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0,
              out float4 outColor : COLOR0) : POSITION0
{
    int4 bytes = D3DCOLORtoUBYTE4(PackedColor);
    outColor = bytes / 255.0;
    return mul(position, WorldViewProjection);
}

float Hash(float2 p)
{
    return frac(sin(dot(p, float2(12.9898, 78.233))) * 43758.5453);
}

float4 MiscPS(float4 color : COLOR0, float2 texCoord : TEXCOORD0) : COLOR0
{
    float h = Hash(floor(texCoord * 64.0));
    return color * (0.75 + 0.25 * h);
}

technique Misc
{
    pass P0
    {
        VertexShader = compile vs_2_0 MiscVS();
        PixelShader = compile ps_2_0 MiscPS();
    }
}
