// Vertex texture fetch: tex2Dlod in a vs_3_0 vertex shader displaces a height field.
float4x4 WorldViewProjection;
float HeightScale = 0.25;
texture2D HeightMap;
sampler2D HeightSampler = sampler_state
{
    Texture = (HeightMap);
    MinFilter = Point;
    MagFilter = Point;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

struct VSOutput
{
    float4 Position : POSITION0;
    float Height : TEXCOORD0;
};

VSOutput DisplaceVS(float4 position : POSITION0, float2 texCoord : TEXCOORD0)
{
    VSOutput output;
    float height = tex2Dlod(HeightSampler, float4(texCoord, 0.0, 0.0)).r;
    position.y += height * HeightScale;
    output.Position = mul(position, WorldViewProjection);
    output.Height = height;
    return output;
}

float4 HeightPS(float height : TEXCOORD0) : COLOR0
{
    return lerp(float4(0.1, 0.3, 0.1, 1.0), float4(0.9, 0.9, 0.9, 1.0), height);
}

technique Terrain
{
    pass P0
    {
        VertexShader = compile vs_3_0 DisplaceVS();
        PixelShader = compile ps_3_0 HeightPS();
    }
}
