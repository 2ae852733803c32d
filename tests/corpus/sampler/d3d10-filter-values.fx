// D3D10 Filter values, MaxAnisotropy, MipLODBias, MaxLOD and a float4 BorderColor.
float4x4 WorldViewProjection;
Texture2D Detail;

SamplerState PointSampler { Filter = MIN_MAG_MIP_POINT; };
SamplerState MixedSampler { Filter = MIN_POINT_MAG_LINEAR_MIP_POINT; AddressU = Mirror; };
SamplerState AnisoSampler
{
    Filter = ANISOTROPIC;
    MaxAnisotropy = 16;
    AddressU = Border;
    AddressV = Border;
    BorderColor = float4(1.0, 0.0, 1.0, 1.0);
    MipLODBias = 0.5;
    MaxLOD = 4;
};

float4 FilterVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : SV_Position
{
    return mul(position, WorldViewProjection);
}

float4 FilterPS(float4 position : SV_Position, float2 texCoord : TEXCOORD0) : SV_Target
{
    return Detail.Sample(PointSampler, texCoord) * 0.25
         + Detail.Sample(MixedSampler, texCoord) * 0.25
         + Detail.Sample(AnisoSampler, texCoord * 1.2 - 0.1) * 0.5;
}

technique10 Filters
{
    pass P0
    {
        VertexShader = compile vs_4_0 FilterVS();
        PixelShader = compile ps_4_0 FilterPS();
    }
}
