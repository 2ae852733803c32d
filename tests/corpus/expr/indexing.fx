// Indexing vectors, matrix rows, matrix elements and arrays, for reading and writing.
float4x4 WorldViewProjection;
float4x4 World;
float4 Weights[3];

float4 IndexVS(float4 position : POSITION0, float3 normal : NORMAL0,
               out float3 outNormal : TEXCOORD0) : POSITION0
{
    float3x3 rotation;
    rotation[0] = World[0].xyz;
    rotation[1] = World[1].xyz;
    rotation[2] = World[2].xyz;
    outNormal = mul(normal, rotation);
    outNormal.x += World[3][0] * 0.0;
    return mul(position, WorldViewProjection);
}

float4 IndexPS(float3 normal : TEXCOORD0) : COLOR0
{
    float3 n = normalize(normal);
    float4 color = 0;
    for (int i = 0; i < 3; i++)
    {
        color[i] = n[i] * Weights[i][i] + Weights[i].w;
    }
    color[3] = 1.0;
    return color;
}

technique Indexing
{
    pass P0
    {
        VertexShader = compile vs_3_0 IndexVS();
        PixelShader = compile ps_3_0 IndexPS();
    }
}
