// Every scalar type: bool, int, uint, dword, half, float and double.
float4x4 WorldViewProjection;
bool UseTint = true;
int Steps = 4;
uint Seed = 7u;
dword Mask = 0xFF;
half Softness = 0.5h;
float Strength = 0.75f;
double Precise = 1.0;

float4 ScalarVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ScalarPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float steps = (float)Steps;
    float quantized = floor(texCoord.x * steps) / steps;
    float seed = (float)Seed / 16.0 + (float)Mask / 255.0;
    half soft = Softness * (half)quantized;
    float value = UseTint ? Strength * soft : seed;
    return float4(value, (float)Precise * quantized, seed, 1.0);
}

technique Scalars
{
    pass P0
    {
        VertexShader = compile vs_2_0 ScalarVS();
        PixelShader = compile ps_2_0 ScalarPS();
    }
}
