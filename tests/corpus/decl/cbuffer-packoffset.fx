// A constant buffer with packoffset placements, as SM4 effects declare their parameters.
cbuffer PerObject : register(b0)
{
    float4x4 WorldViewProjection : packoffset(c0);
    float4 Tint : packoffset(c4);
    float Intensity : packoffset(c5.x);
    float2 UVScale : packoffset(c5.y);
};

float4 BufferVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : SV_Position
{
    texCoord *= UVScale;
    return mul(position, WorldViewProjection);
}

float4 BufferPS(float4 position : SV_Position, float2 texCoord : TEXCOORD0) : SV_Target
{
    return Tint * Intensity * float4(frac(texCoord), 1.0, 1.0);
}

technique Buffered
{
    pass P0
    {
        VertexShader = compile vs_4_0 BufferVS();
        PixelShader = compile ps_4_0 BufferPS();
    }
}
