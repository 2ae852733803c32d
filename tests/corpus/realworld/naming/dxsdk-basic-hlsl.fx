//--------------------------------------------------------------------------------------
// File: dxsdk-basic-hlsl.fx
//
// A textured mesh under one directional light, written the way the DirectX SDK's
// samples write their effects: the application's camera, light and material classes
// set every global before each frame, so none of them is given a value here.
//--------------------------------------------------------------------------------------


//--------------------------------------------------------------------------------------
// Globals the application sets
//--------------------------------------------------------------------------------------
float4x4 g_mWorld;                  // object to world
float4x4 g_mWorldViewProjection;    // object to clip space
float    g_fTime;                   // seconds since the sample started

float3   g_LightDir;                // unit vector from the surface towards the light
float4   g_LightDiffuse;            // the light's colour
float4   g_MaterialAmbientColor;    // the mesh material's ambient term
float4   g_MaterialDiffuseColor;    // the mesh material's diffuse term

texture  g_MeshTexture;             // the mesh's diffuse texture, from its .x file


//--------------------------------------------------------------------------------------
// Samplers
//--------------------------------------------------------------------------------------
sampler MeshTextureSampler =
sampler_state
{
    Texture = <g_MeshTexture>;
    MipFilter = LINEAR;
    MinFilter = LINEAR;
    MagFilter = LINEAR;
};


//--------------------------------------------------------------------------------------
// Vertex shader: lighting per vertex, the mesh swelling slowly when bPulse is set
//--------------------------------------------------------------------------------------
struct VS_OUTPUT
{
    float4 Position   : POSITION;
    float4 Diffuse    : COLOR0;
    float2 TextureUV  : TEXCOORD0;
};

VS_OUTPUT SceneVS( float4 vPos : POSITION,
                   float3 vNormal : NORMAL,
                   float2 vTexCoord0 : TEXCOORD0,
                   uniform bool bTexture,
                   uniform bool bPulse )
{
    VS_OUTPUT Output;

    float fSwell = bPulse ? 0.03f * ( 1 + sin( g_fTime * 2.0f ) ) : 0.0f;
    float4 vObjectPos = float4( vPos.xyz + vNormal * fSwell, 1.0f );
    Output.Position = mul( vObjectPos, g_mWorldViewProjection );

    float3 vWorldNormal = normalize( mul( vNormal, (float3x3)g_mWorld ) );
    float  fLambert = max( 0, dot( vWorldNormal, g_LightDir ) );
    Output.Diffuse = float4( g_MaterialAmbientColor.rgb + g_MaterialDiffuseColor.rgb * g_LightDiffuse.rgb * fLambert, 1 );

    Output.TextureUV = bTexture ? vTexCoord0 : float2( 0, 0 );
    return Output;
}


//--------------------------------------------------------------------------------------
// Pixel shader: the lit colour, times the texture when bTexture is set
//--------------------------------------------------------------------------------------
float4 ScenePS( VS_OUTPUT In, uniform bool bTexture ) : COLOR0
{
    float4 vColor = In.Diffuse;
    if( bTexture )
        vColor *= tex2D( MeshTextureSampler, In.TextureUV );
    return vColor;
}


//--------------------------------------------------------------------------------------
// Techniques: the sample's menu picks one
//--------------------------------------------------------------------------------------
technique RenderSceneWithTexture
{
    pass P0
    {
        VertexShader = compile vs_2_0 SceneVS( true, true );
        PixelShader  = compile ps_2_0 ScenePS( true );
    }
}

technique RenderSceneNoTexture
{
    pass P0
    {
        VertexShader = compile vs_2_0 SceneVS( false, false );
        PixelShader  = compile ps_2_0 ScenePS( false );
    }
}
