//--------------------------------------------------------------------------------------
// File: dxsdk-texture-shader.fx
//
// A tiled floor whose texture is made by a texture shader: the application calls
// D3DXCreateTextureShader on the function the texture's annotations name and fills
// the texture with D3DXFillTextureTX once, at the size they give. The tile colours
// come from a hash of the tile's index, the grout from the distance to its edge.
//--------------------------------------------------------------------------------------

float4x4 g_mWorld;                  // World matrix
float4x4 g_mWorldViewProjection;    // World * View * Projection
float3   g_LightDir;                // Direction to the light, world space

#define TILES 6

texture g_txTiles
<
    string function = "GenerateTiles";
    string target = "tx_1_0";
    int width = 128;
    int height = 128;
>;

sampler g_samTiles =
sampler_state
{
    Texture = <g_txTiles>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};


//--------------------------------------------------------------------------------------
// Texture shader: called once per texel with the texel's centre (0..1) and its size
//--------------------------------------------------------------------------------------
float4 GenerateTiles( float2 vTexCoord : POSITION, float2 vTexelSize : PSIZE ) : COLOR
{
    float2 vCell = vTexCoord * TILES;
    float2 vIndex = floor( vCell );
    float2 vInCell = frac( vCell );

    // A repeatable pseudo-random number per tile
    float fHash = frac( sin( dot( vIndex, float2( 12.9898, 78.233 ) ) ) * 43758.5453 );
    float3 vTile = lerp( float3( 0.55, 0.25, 0.15 ), float3( 0.85, 0.65, 0.40 ), fHash );

    // Grout where the texel is within 6% of a tile edge
    float2 vEdge = min( vInCell, 1 - vInCell );
    float fGrout = step( min( vEdge.x, vEdge.y ), 0.06 );

    return float4( lerp( vTile, float3( 0.2, 0.2, 0.22 ), fGrout ), 1 );
}


//--------------------------------------------------------------------------------------
// Shaders
//--------------------------------------------------------------------------------------
struct VS_OUTPUT
{
    float4 Position : POSITION;
    float2 Tex      : TEXCOORD0;
    float3 Normal   : TEXCOORD1;
};

VS_OUTPUT TiledVS( float4 vPos : POSITION, float3 vNormal : NORMAL, float2 vTex : TEXCOORD0 )
{
    VS_OUTPUT Output;
    Output.Position = mul( vPos, g_mWorldViewProjection );
    Output.Normal = mul( vNormal, (float3x3)g_mWorld );
    Output.Tex = vTex * float2( 2, 1 );
    return Output;
}

float4 TiledPS( VS_OUTPUT In ) : COLOR0
{
    float fLight = saturate( dot( normalize( In.Normal ), g_LightDir ) ) * 0.75 + 0.25;
    return float4( tex2D( g_samTiles, In.Tex ).rgb * fLight, 1 );
}


technique RenderTiled
{
    pass P0
    {
        VertexShader = compile vs_2_0 TiledVS();
        PixelShader  = compile ps_2_0 TiledPS();
    }
}
