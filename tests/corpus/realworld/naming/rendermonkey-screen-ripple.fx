//**************************************************************//
//  Effect File exported by RenderMonkey 1.6
//
//  - A screen-space pass drawn on RenderMonkey's
//    ScreenAlignedQuad model: the vertex shader passes the quad
//    through, the pixel shader ripples the scene texture out from
//    the centre over time.
//**************************************************************//

//--------------------------------------------------------------//
// Screen Ripple
//--------------------------------------------------------------//
//--------------------------------------------------------------//
// Ripple
//--------------------------------------------------------------//
string Screen_Ripple_Ripple_ScreenAlignedQuad : ModelData = "..\\..\\Media\\Models\\ScreenAlignedQuad.3ds";

struct VS_OUTPUT
{
   float4 Pos: POSITION;
   float2 texCoord: TEXCOORD0;
};

VS_OUTPUT Screen_Ripple_Ripple_Vertex_Shader_main( float4 Pos: POSITION )
{
   VS_OUTPUT Out;

   // The quad is already in clip space; v runs down the screen.
   Out.Pos = float4( Pos.xy, 0, 1 );
   Out.texCoord = Pos.xy * float2( 0.5, -0.5 ) + 0.5;

   return Out;
}



texture Scene_Tex : RenderColorTarget
<
   float2 RenderTargetDimensions = {512,512};
   string Format = "D3DFMT_A8R8G8B8";
   float  ClearDepth = 1.000000;
   int    ClearColor = -16777216;
>;
sampler Scene = sampler_state
{
   Texture = (Scene_Tex);
   ADDRESSU = CLAMP;
   ADDRESSV = CLAMP;
   MAGFILTER = LINEAR;
   MINFILTER = LINEAR;
   MIPFILTER = NONE;
};
float fTime0_X : Time0_X;
float fWaveCount
<
   string UIName = "fWaveCount";
   string UIWidget = "Numeric";
   bool UIVisible =  true;
   float UIMin = 1.00;
   float UIMax = 40.00;
> = float( 18.00 );
float fStrength
<
   string UIName = "fStrength";
   string UIWidget = "Numeric";
   bool UIVisible =  true;
   float UIMin = 0.00;
   float UIMax = 0.05;
> = float( 0.02 );

float4 Screen_Ripple_Ripple_Pixel_Shader_main( float2 texCoord: TEXCOORD0 ) : COLOR
{
   float2 vFromCentre = texCoord - 0.5;
   float  fDistance   = length( vFromCentre );
   float  fWave       = sin( fDistance * fWaveCount * 6.2832 - fTime0_X * 4.0 );

   // Push the lookup along the radius, fading the ripple out at the edges.
   float2 vOffset     = vFromCentre / max( fDistance, 0.001 ) * fWave * fStrength * saturate( 1.0 - fDistance * 1.4 );
   float4 vScene      = tex2D( Scene, texCoord + vOffset );

   return float4( vScene.rgb * ( 0.9 + 0.1 * fWave ), 1 );
}



//--------------------------------------------------------------//
// Technique Section for Screen Ripple
//--------------------------------------------------------------//
technique Screen_Ripple
{
   pass Ripple
   {
      CULLMODE = NONE;
      ZENABLE = FALSE;

      VertexShader = compile vs_1_1 Screen_Ripple_Ripple_Vertex_Shader_main();
      PixelShader = compile ps_2_0 Screen_Ripple_Ripple_Pixel_Shader_main();
   }

}
