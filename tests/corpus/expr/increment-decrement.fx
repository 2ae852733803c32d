// Prefix and postfix ++ and -- as statements and inside expressions.
float4x4 WorldViewProjection;

float4 StepVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 StepPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    int i = 0;
    int j = 10;
    float total = 0.0;
    while (i < 4)
    {
        total += texCoord.x * i++;
        --j;
    }
    int before = j--;
    int after = ++i;
    float f = 0.5;
    f++;
    --f;
    return float4(total * 0.1, before * 0.1, after * 0.1, f);
}

technique Steps
{
    pass P0
    {
        VertexShader = compile vs_3_0 StepVS();
        PixelShader = compile ps_3_0 StepPS();
    }
}
