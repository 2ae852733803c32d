// Nested blocks: a name declared in an inner block shadows the outer one, then ends.
float4x4 WorldViewProjection;
float Scale = 2.0;

float4 ScopeVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ScopePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float value = texCoord.x;
    {
        float value = texCoord.y * Scale;
        {
            float Scale = 0.5;
            value *= Scale;
        }
        texCoord.x += value;
    }
    for (int i = 0; i < 2; i++)
    {
        float value = i * 0.25;
        texCoord.y += value;
    }
    return float4(value, texCoord, 1.0);
}

technique Scopes
{
    pass P0
    {
        VertexShader = compile vs_3_0 ScopeVS();
        PixelShader = compile ps_3_0 ScopePS();
    }
}
