// for loops: counting up and down, a declaration in the initializer, an empty clause.
float4x4 WorldViewProjection;
texture2D Source;
sampler2D SourceSampler = sampler_state { Texture = <Source>; AddressU = Clamp; AddressV = Clamp; };
float2 TexelSize = float2(1.0 / 512.0, 1.0 / 512.0);

float4 ForVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ForPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    for (int x = -2; x <= 2; x++)
    {
        for (int y = 2; y >= -2; --y)
        {
            sum += tex2D(SourceSampler, texCoord + float2(x, y) * TexelSize);
        }
    }
    int k = 0;
    for (; k < 3;)
    {
        sum *= 0.99;
        k += 1;
    }
    return sum / 25.0;
}

technique Loops
{
    pass P0
    {
        VertexShader = compile vs_3_0 ForVS();
        PixelShader = compile ps_3_0 ForPS();
    }
}
