//------------------------------------------------------
//--                                                  --
//--   Chapter 12: a planet from space                --
//--   Day side lit by the sun, the night side a      --
//--   little lit by its cities, and a thin haze      --
//--   where the surface turns away from the camera.  --
//--   The game sets every x-constant each frame.     --
//--                                                  --
//------------------------------------------------------

//------- Constants --------
float4x4 xWorld;
float4x4 xView;
float4x4 xProjection;
float3 xLightDirection;
float3 xCamPos;
float xAmbient;
bool xEnableLighting;

float4 xHazeColor = float4(0.35f, 0.6f, 1.0f, 1.0f);

//------- Texture Samplers --------
Texture xTexture;
sampler TextureSampler = sampler_state { texture = <xTexture>; magfilter = LINEAR; minfilter = LINEAR; mipfilter = LINEAR; AddressU = wrap; AddressV = clamp; };

//------- Technique: Planet --------

struct PlanetVertexToPixel
{
    float4 Position   : POSITION;
    float2 TexCoords  : TEXCOORD0;
    float3 Normal     : TEXCOORD1;
    float3 ToCamera   : TEXCOORD2;
    float Sunlight    : TEXCOORD3;
};

struct PlanetPixelToFrame
{
    float4 Color : COLOR0;
};

PlanetVertexToPixel PlanetVS(float4 inPos : POSITION, float3 inNormal : NORMAL, float2 inTexCoords : TEXCOORD0)
{
    PlanetVertexToPixel Output = (PlanetVertexToPixel)0;

    float4 worldPos = mul(inPos, xWorld);
    Output.Position = mul(mul(worldPos, xView), xProjection);
    Output.Normal = mul(inNormal, (float3x3)xWorld);
    Output.ToCamera = xCamPos - worldPos.xyz;
    Output.TexCoords = inTexCoords;

    // The lighting switch is tested here: the vertex shader can branch on it.
    Output.Sunlight = 1;
    if (xEnableLighting)
        Output.Sunlight = saturate(dot(normalize(Output.Normal), -normalize(xLightDirection)) * 1.5f);

    return Output;
}

PlanetPixelToFrame PlanetPS(PlanetVertexToPixel PSIn)
{
    PlanetPixelToFrame Output = (PlanetPixelToFrame)0;

    float3 normal = normalize(PSIn.Normal);
    float sunlight = PSIn.Sunlight;

    // Cities only show where the sun does not reach
    float4 ground = tex2D(TextureSampler, PSIn.TexCoords);
    float3 night = ground.rgb * float3(1.0f, 0.8f, 0.4f) * 0.15f;
    float3 day = ground.rgb * saturate(sunlight + xAmbient);

    float edge = 1 - saturate(dot(normal, normalize(PSIn.ToCamera)));
    float haze = edge * edge * edge * (0.3f + 0.7f * sunlight);

    Output.Color = float4(lerp(night, day, sunlight) + xHazeColor.rgb * haze, 1);
    return Output;
}

technique Planet
{
    pass Pass0
    {
        VertexShader = compile vs_2_0 PlanetVS();
        PixelShader  = compile ps_2_0 PlanetPS();
    }
}
