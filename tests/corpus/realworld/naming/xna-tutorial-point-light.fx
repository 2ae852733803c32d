//------------------------------------------------------
//--                                                  --
//--   Chapter 15: a lamp in the room                 --
//--   Per-pixel light from one lamp at xLightPos,    --
//--   weakening with distance; xLightPower scales    --
//--   it. The first step towards shadow mapping.     --
//--                                                  --
//------------------------------------------------------

//------- Constants --------
float4x4 xWorldViewProjection;
float4x4 xWorld;
float3 xLightPos;
float xLightPower;
float xAmbient;
float xLightRange = 8.0f;

//------- Texture Samplers --------
Texture xTexture;
sampler TextureSampler = sampler_state { texture = <xTexture>; magfilter = LINEAR; minfilter = LINEAR; mipfilter = LINEAR; AddressU = mirror; AddressV = mirror; };

//------- Technique: Lamp --------

struct LampVertexToPixel
{
    float4 Position   : POSITION;
    float2 TexCoords  : TEXCOORD0;
    float3 Normal     : TEXCOORD1;
    float3 WorldPos   : TEXCOORD2;
};

struct LampPixelToFrame
{
    float4 Color : COLOR0;
};

LampVertexToPixel LampVS(float4 inPos : POSITION, float3 inNormal : NORMAL, float2 inTexCoords : TEXCOORD0)
{
    LampVertexToPixel Output = (LampVertexToPixel)0;

    Output.Position = mul(inPos, xWorldViewProjection);
    Output.WorldPos = mul(inPos, xWorld).xyz;
    Output.Normal = mul(inNormal, (float3x3)xWorld);
    Output.TexCoords = inTexCoords;

    return Output;
}

LampPixelToFrame LampPS(LampVertexToPixel PSIn)
{
    LampPixelToFrame Output = (LampPixelToFrame)0;

    float3 toLight = xLightPos - PSIn.WorldPos;
    float distance = length(toLight);
    float facing = saturate(dot(normalize(PSIn.Normal), toLight / distance));
    float falloff = saturate(1 - distance / xLightRange);

    float4 baseColor = tex2D(TextureSampler, PSIn.TexCoords);
    Output.Color = float4(baseColor.rgb * (facing * falloff * xLightPower + xAmbient), 1);

    return Output;
}

technique Lamp
{
    pass Pass0
    {
        VertexShader = compile vs_2_0 LampVS();
        PixelShader  = compile ps_2_0 LampPS();
    }
}
