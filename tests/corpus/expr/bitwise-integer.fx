// Integer bitwise and shift operators (SM4 targets), with compound forms.
float4x4 WorldViewProjection;
uint Flags = 5;

float4 BitsVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : SV_Position
{
    return mul(position, WorldViewProjection);
}

float4 BitsPS(float4 position : SV_Position, float2 texCoord : TEXCOORD0) : SV_Target
{
    uint2 pixel = (uint2)position.xy;
    uint pattern = (pixel.x ^ pixel.y) & 7u;
    uint shifted = (Flags << 2) | (Flags >> 1);
    int inverted = ~(int)pattern;
    uint packed = pattern;
    packed <<= 4;
    packed |= Flags & 0xF;
    packed ^= 0x30;
    packed >>= 1;
    packed &= 0xFF;
    return float4(pattern / 7.0, (shifted & 1) ? 1.0 : 0.0, (inverted & 3) / 3.0, packed / 255.0);
}

technique Bits
{
    pass P0
    {
        VertexShader = compile vs_4_0 BitsVS();
        PixelShader = compile ps_4_0 BitsPS();
    }
}
