// One texture read through two samplers with different filtering and addressing.
float4x4 WorldViewProjection;
texture2D Pattern;

sampler2D SharpSampler = sampler_state
{
    Texture = <Pattern>;
    MinFilter = Point;
    MagFilter = Point;
    MipFilter = Point;
};

sampler2D SmoothSampler = sampler_state
{
    Texture = <Pattern>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
};

float4 SharedVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 SharedPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return texCoord.x < 0.5 ? tex2D(SharpSampler, texCoord) : tex2D(SmoothSampler, texCoord);
}

technique Shared
{
    pass P0
    {
        VertexShader = compile vs_2_0 SharedVS();
        PixelShader = compile ps_2_0 SharedPS();
    }
}
