//**************************************************************//
//  Effect File exported by RenderMonkey 1.6
//
//  - The workspace binds RenderMonkey's predefined variables
//    (matWorldViewProjection, matWorldInverseTranspose,
//    vViewPosition, fTime0_X) through their semantics.
//**************************************************************//

//--------------------------------------------------------------//
// Wobble
//--------------------------------------------------------------//
//--------------------------------------------------------------//
// Pass 0
//--------------------------------------------------------------//
string Effects_Wobble_Pass_0_Model : ModelData = "..\\..\\Media\\Models\\Sphere.3ds";

float4x4 matWorldViewProjection : WorldViewProjection;
float4x4 matWorldInverseTranspose : WorldInverseTranspose;
float4x4 matWorld : World;
float4 vViewPosition : ViewPosition;
float fTime0_X : Time0_X;

float fAmplitude
<
   string UIName = "fAmplitude";
   string UIWidget = "Numeric";
   bool UIVisible =  true;
   float UIMin = 0.00;
   float UIMax = 0.30;
> = float( 0.08 );
float fFrequency
<
   string UIName = "fFrequency";
   string UIWidget = "Numeric";
   bool UIVisible =  true;
   float UIMin = 1.00;
   float UIMax = 20.00;
> = float( 9.00 );
float fSpeed
<
   string UIName = "fSpeed";
   string UIWidget = "Numeric";
   bool UIVisible =  true;
   float UIMin = 0.00;
   float UIMax = 10.00;
> = float( 3.00 );

struct VS_INPUT
{
   float4 Position : POSITION0;
   float3 Normal :   NORMAL0;

};

struct VS_OUTPUT
{
   float4 Position :   POSITION0;
   float3 Normal :     TEXCOORD0;
   float3 ViewDir :    TEXCOORD1;
   float  Phase :      TEXCOORD2;

};

VS_OUTPUT Effects_Wobble_Pass_0_Vertex_Shader_vs_main( VS_INPUT Input )
{
   VS_OUTPUT Output;

   // Rings of bulges run up the model: each vertex moves along its normal.
   float fPhase     = Input.Position.y * fFrequency + fTime0_X * fSpeed;
   float4 vMoved    = Input.Position + float4( Input.Normal * sin( fPhase ) * fAmplitude, 0.0f );

   Output.Position  = mul( vMoved, matWorldViewProjection );
   Output.Normal    = mul( Input.Normal, (float3x3) matWorldInverseTranspose );
   Output.ViewDir   = vViewPosition.xyz - mul( vMoved, matWorld ).xyz;
   Output.Phase     = sin( fPhase );

   return( Output );

}



float4 vCrestColor
<
   string UIName = "vCrestColor";
   string UIWidget = "Color";
   bool UIVisible =  true;
> = float4( 1.00, 0.62, 0.20, 1.00 );
float4 vTroughColor
<
   string UIName = "vTroughColor";
   string UIWidget = "Color";
   bool UIVisible =  true;
> = float4( 0.20, 0.10, 0.45, 1.00 );

struct PS_INPUT
{
   float3 Normal :     TEXCOORD0;
   float3 ViewDir :    TEXCOORD1;
   float  Phase :      TEXCOORD2;

};

float4 Effects_Wobble_Pass_0_Pixel_Shader_ps_main( PS_INPUT Input ) : COLOR0
{
   float3 vN      = normalize( Input.Normal );
   float3 vV      = normalize( Input.ViewDir );
   float  fFacing = saturate( dot( vN, vV ) );
   float4 vColor  = lerp( vTroughColor, vCrestColor, Input.Phase * 0.5f + 0.5f );

   return( float4( vColor.rgb * ( 0.35f + 0.65f * fFacing ), 1.0f ) );

}



//--------------------------------------------------------------//
// Technique Section for Effects
//--------------------------------------------------------------//
technique Wobble
{
   pass Pass_0
   {
      VertexShader = compile vs_1_1 Effects_Wobble_Pass_0_Vertex_Shader_vs_main();
      PixelShader = compile ps_2_0 Effects_Wobble_Pass_0_Pixel_Shader_ps_main();
   }

}
