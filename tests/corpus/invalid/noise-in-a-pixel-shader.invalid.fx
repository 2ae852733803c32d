// noise() exists only for texture shaders in D3D9 (fxc: X4532 in a pixel shader); fxcompat
// says so instead of guessing.
float4x4 WorldViewProjection;

float4 NoiseVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 NoisePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float n = noise(texCoord * 8.0);
    return float4(n, n, n, 1.0);
}

technique Noise
{
    pass P0
    {
        VertexShader = compile vs_3_0 NoiseVS();
        PixelShader = compile ps_3_0 NoisePS();
    }
}
