//--------------------------------------------------------------------------------------
// File: dxsdk-point-sprites.fx
//
// Sparks drawn as point sprites: the application streams one vertex per spark
// (its start position, its velocity in NORMAL and a random number in COLOR0)
// and draws them as a point list; the vertex shader moves each one along its
// path and sizes it by distance, the pixel shader shades the sprite.
//--------------------------------------------------------------------------------------

float4x4 g_mWorldViewProj;          // World * View * Projection
float    g_fTime;                   // Seconds since the burst
float    g_fPointSize = 0.12f;      // Sprite size in world units
float    g_fViewportHeight = 512.0f;

texture  g_txSpark;                 // The sprite's image

sampler g_samSpark =
sampler_state
{
    Texture = <g_txSpark>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
};

struct VS_OUTPUT
{
    float4 Position : POSITION;
    float4 Color    : COLOR0;
    float  Size     : PSIZE;
};

VS_OUTPUT SparkVS( float3 vPos : POSITION, float3 vVelocity : NORMAL, float4 vRandom : COLOR0 )
{
    VS_OUTPUT Output;

    // Every spark lives two seconds, starting at a different moment
    float fAge = frac( g_fTime * 0.5 + vRandom.x ) * 2.0;
    float3 vWorld = vPos + vVelocity * fAge + float3( 0, -0.35, 0 ) * fAge * fAge;

    Output.Position = mul( float4( vWorld, 1 ), g_mWorldViewProj );
    Output.Size = g_fPointSize * g_fViewportHeight / max( Output.Position.w, 0.1 );

    float fFade = saturate( 1.0 - fAge * 0.5 );
    Output.Color = float4( lerp( float3( 1.0, 0.9, 0.4 ), float3( 1.0, 0.3, 0.1 ), vRandom.y ), fFade );
    return Output;
}

float4 SparkPS( float4 Color : COLOR0, float2 Tex : TEXCOORD0 ) : COLOR0
{
    return tex2D( g_samSpark, Tex ) * Color;
}

technique RenderSparks
{
    pass P0
    {
        PointSpriteEnable = true;
        AlphaBlendEnable = true;
        SrcBlend = SrcAlpha;
        DestBlend = One;
        ZWriteEnable = false;

        VertexShader = compile vs_2_0 SparkVS();
        PixelShader  = compile ps_2_0 SparkPS();
    }
}
