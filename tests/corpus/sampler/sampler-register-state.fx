// A sampler with both a register binding and a sampler_state, and a texture with annotations.
float4x4 WorldViewProjection;
texture2D Lightmap < string ResourceName = "lightmap.png"; string UIName = "Lightmap"; >;

sampler2D LightmapSampler : register(s3) = sampler_state
{
    Texture = <Lightmap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
};

float4 LightmapVS(float4 position : POSITION0, inout float2 lightmapCoord : TEXCOORD1) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 LightmapPS(float2 lightmapCoord : TEXCOORD1) : COLOR0
{
    return tex2D(LightmapSampler, lightmapCoord) * 2.0;
}

technique Lightmapped
{
    pass P0
    {
        VertexShader = compile vs_2_0 LightmapVS();
        PixelShader = compile ps_2_0 LightmapPS();
    }
}
