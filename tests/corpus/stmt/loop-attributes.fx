// [unroll], [unroll(n)], [loop] and [fastopt] on for, while and do loops.
float4x4 WorldViewProjection;
float4 Kernel[5];
int Count = 5;

float4 AttrVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 AttrPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    [unroll]
    for (int i = 0; i < 5; i++)
    {
        sum += Kernel[i] * texCoord.x;
    }
    [unroll(4)]
    for (int j = 0; j < 4; j++)
    {
        sum.x += j * 0.01;
    }
    int k = 0;
    [loop]
    while (k < Count)
    {
        sum.y += 0.01;
        k++;
    }
    [fastopt]
    do
    {
        sum.z *= 0.5;
        k--;
    } while (k > 0);
    return sum;
}

technique Attributes
{
    pass P0
    {
        VertexShader = compile vs_3_0 AttrVS();
        PixelShader = compile ps_3_0 AttrPS();
    }
}
