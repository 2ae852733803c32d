// Relational, equality and logical operators, with short-circuit operands and '!'.
float4x4 WorldViewProjection;
float Threshold = 0.5;
bool Enabled = true;

float4 LogicVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 LogicPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    bool lower = texCoord.x < Threshold && texCoord.y <= Threshold;
    bool upper = texCoord.x > Threshold || texCoord.y >= Threshold;
    bool same = texCoord.x == texCoord.y;
    bool differ = texCoord.x != texCoord.y;
    bool pick = !Enabled || lower && !upper;
    float r = pick ? 1.0 : 0.0;
    float g = (same || differ) && Enabled ? 0.5 : 0.0;
    return float4(r, g, (float)lower, 1.0);
}

technique Logic
{
    pass P0
    {
        VertexShader = compile vs_2_0 LogicVS();
        PixelShader = compile ps_2_0 LogicPS();
    }
}
