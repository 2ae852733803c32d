//--------------------------------------------------------------------------------------
// File: dxsdk-env-mapping.fx
//
// A shiny textured mesh: the diffuse texture is blended with the reflection of the
// environment cube map by a Fresnel-like term, as the SDK's environment mapping
// samples do. The application loads the cube map and sets the camera each frame.
//--------------------------------------------------------------------------------------

float4x4 g_mWorld;                  // World matrix
float4x4 g_mWorldViewProjection;    // World * View * Projection
float3   g_vEyePt;                  // Camera position in world space
float3   g_LightDir;                // Direction to the light, world space

float    g_fReflectivity = 0.6f;    // How much of the environment shows at normal incidence

texture  g_txDiffuse;               // The mesh's own texture
texture  g_txEnvMap;                // The environment, a cube map

sampler g_samDiffuse =
sampler_state
{
    Texture = <g_txDiffuse>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
};

samplerCUBE g_samEnvMap =
sampler_state
{
    Texture = <g_txEnvMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
};


//--------------------------------------------------------------------------------------
// Vertex shader
//--------------------------------------------------------------------------------------
void EnvMapVS( float4 vPos : POSITION,
               float3 vNormal : NORMAL,
               float2 vTex : TEXCOORD0,
               out float4 oPos : POSITION,
               out float2 oTex : TEXCOORD0,
               out float3 oNormal : TEXCOORD1,
               out float3 oToEye : TEXCOORD2 )
{
    oPos = mul( vPos, g_mWorldViewProjection );
    oTex = vTex;
    oNormal = mul( vNormal, (float3x3)g_mWorld );
    oToEye = g_vEyePt - mul( vPos, g_mWorld ).xyz;
}


//--------------------------------------------------------------------------------------
// Pixel shader
//--------------------------------------------------------------------------------------
float4 EnvMapPS( float2 Tex : TEXCOORD0,
                 float3 Normal : TEXCOORD1,
                 float3 ToEye : TEXCOORD2 ) : COLOR0
{
    float3 vN = normalize( Normal );
    float3 vE = normalize( ToEye );

    // Reflect the eye vector about the normal to look up the environment
    float3 vR = 2 * dot( vE, vN ) * vN - vE;
    float4 vEnv = texCUBE( g_samEnvMap, vR );

    float fDiffuse = saturate( dot( vN, g_LightDir ) ) * 0.7f + 0.3f;
    float4 vBase = tex2D( g_samDiffuse, Tex ) * fDiffuse;

    float fFresnel = g_fReflectivity + ( 1 - g_fReflectivity ) * pow( 1 - saturate( dot( vN, vE ) ), 4 );
    return float4( lerp( vBase.rgb, vEnv.rgb, fFresnel ), 1 );
}


//--------------------------------------------------------------------------------------
// Techniques
//--------------------------------------------------------------------------------------
technique RenderEnvMapped
{
    pass P0
    {
        VertexShader = compile vs_2_0 EnvMapVS();
        PixelShader  = compile ps_2_0 EnvMapPS();
    }
}
