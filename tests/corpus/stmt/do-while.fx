// do/while runs its body at least once.
float4x4 WorldViewProjection;
int Octaves = 3;

float4 DoVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 DoPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float value = 0.0;
    float amplitude = 0.5;
    float frequency = 1.0;
    int octave = 0;
    do
    {
        value += amplitude * sin(texCoord.x * frequency * 6.28318);
        amplitude *= 0.5;
        frequency *= 2.0;
        octave++;
    } while (octave < Octaves);
    return float4(value.xxx * 0.5 + 0.5, 1.0);
}

technique Do
{
    pass P0
    {
        VertexShader = compile vs_3_0 DoVS();
        PixelShader = compile ps_3_0 DoPS();
    }
}
