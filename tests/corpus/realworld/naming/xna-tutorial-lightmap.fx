//------------------------------------------------------
//--                                                  --
//--   Series 2, lesson 9: baked light maps           --
//--   A wall texture on the first UV set, the baked  --
//--   lighting on the second, multiplied together.   --
//--                                                  --
//------------------------------------------------------

//------- Constants --------
float4x4 xWorldViewProjection;
float xLightMapStrength = 1.6f;

//------- Texture Samplers --------

Texture xTexture;
sampler TextureSampler = sampler_state { texture = <xTexture>; magfilter = LINEAR; minfilter = LINEAR; mipfilter = LINEAR; AddressU = wrap; AddressV = wrap; };

Texture xLightMap;
sampler LightMapSampler = sampler_state { texture = <xLightMap>; magfilter = LINEAR; minfilter = LINEAR; mipfilter = LINEAR; AddressU = clamp; AddressV = clamp; };

//------- Technique: LightMapped --------

struct LMVertexToPixel
{
    float4 Position      : POSITION;
    float2 TextureCoords : TEXCOORD0;
    float2 LightMapCoords: TEXCOORD1;
};

struct LMPixelToFrame
{
    float4 Color : COLOR0;
};

LMVertexToPixel LightMappedVS( float4 inPos : POSITION, float2 inTexCoords : TEXCOORD0, float2 inLightMapCoords : TEXCOORD1)
{
    LMVertexToPixel Output = (LMVertexToPixel)0;

    Output.Position = mul(inPos, xWorldViewProjection);
    Output.TextureCoords = inTexCoords * 3;
    Output.LightMapCoords = inLightMapCoords;

    return Output;
}

LMPixelToFrame LightMappedPS(LMVertexToPixel PSIn)
{
    LMPixelToFrame Output = (LMPixelToFrame)0;

    float4 baseColor = tex2D(TextureSampler, PSIn.TextureCoords);
    float4 lighting = tex2D(LightMapSampler, PSIn.LightMapCoords);
    Output.Color = float4(saturate(baseColor.rgb * lighting.rgb * xLightMapStrength), 1);

    return Output;
}

technique LightMapped
{
    pass Pass0
    {
        VertexShader = compile vs_1_1 LightMappedVS();
        PixelShader  = compile ps_2_0 LightMappedPS();
    }
}
