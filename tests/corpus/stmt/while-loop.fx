// A while loop with a compound condition, used for a short iterative refinement.
float4x4 WorldViewProjection;
float Target = 0.7;

float4 WhileVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 WhilePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float low = 0.0;
    float high = 1.0;
    int steps = 0;
    while (steps < 8 && high - low > 0.01)
    {
        float middle = (low + high) * 0.5;
        if (middle * middle < Target * texCoord.x)
            low = middle;
        else
            high = middle;
        steps++;
    }
    return float4(low, high, steps / 8.0, 1.0);
}

technique While
{
    pass P0
    {
        VertexShader = compile vs_3_0 WhileVS();
        PixelShader = compile ps_3_0 WhilePS();
    }
}
