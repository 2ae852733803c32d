// The remaining filter and address values: None, Point, Border, MirrorOnce.
float4x4 WorldViewProjection;
texture2D Lookup;

sampler2D PointSampler = sampler_state
{
    Texture = <Lookup>;
    MinFilter = Point;
    MagFilter = Point;
    MipFilter = None;
    AddressU = Border;
    AddressV = MirrorOnce;
    BorderColor = 0xFF00FF00;
};

sampler2D NoneSampler = sampler_state
{
    Texture = <Lookup>;
    MinFilter = None;
    MagFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

float4 ValuesVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 ValuesPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float2 outside = texCoord * 1.5 - 0.25;
    return lerp(tex2D(PointSampler, outside), tex2D(NoneSampler, texCoord), 0.5);
}

technique Values
{
    pass P0
    {
        VertexShader = compile vs_2_0 ValuesVS();
        PixelShader = compile ps_2_0 ValuesPS();
    }
}
