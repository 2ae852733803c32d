// Every DX9 sampler_state field a course effect sets.
float4x4 WorldViewProjection;
texture2D Diffuse;

sampler2D DiffuseSampler = sampler_state
{
    Texture = <Diffuse>;
    MinFilter = Anisotropic;
    MagFilter = Linear;
    MipFilter = Point;
    AddressU = Wrap;
    AddressV = Mirror;
    AddressW = Clamp;
    BorderColor = 0xFF000000;
    MaxAnisotropy = 8;
    MaxMipLevel = 2;
    MipLodBias = -0.5;
    SRGBTexture = false;
};

float4 FieldsVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 FieldsPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return tex2D(DiffuseSampler, texCoord * 4.0);
}

technique Fields
{
    pass P0
    {
        VertexShader = compile vs_2_0 FieldsVS();
        PixelShader = compile ps_2_0 FieldsPS();
    }
}
