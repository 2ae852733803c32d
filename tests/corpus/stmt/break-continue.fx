// break and continue inside nested loops.
float4x4 WorldViewProjection;
float4 Samples[8];

float4 BreakVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 BreakPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    int used = 0;
    for (int i = 0; i < 8; i++)
    {
        if (Samples[i].w <= 0.0)
            continue;
        if (used >= 4)
            break;
        for (int j = 0; j < 2; j++)
        {
            if (j == 1 && texCoord.x > 0.5)
                break;
            sum += Samples[i] * (j + 1);
        }
        used++;
    }
    return used > 0 ? sum / used : float4(0.0, 0.0, 0.0, 1.0);
}

technique BreakContinue
{
    pass P0
    {
        VertexShader = compile vs_3_0 BreakVS();
        PixelShader = compile ps_3_0 BreakPS();
    }
}
