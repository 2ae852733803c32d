//**************************************************************//
//  Effect File exported by RenderMonkey 1.6
//
//  - The workspace's variables were typed in by hand, so they
//    carry no RenderMonkey semantics: the application that loads
//    this file sets matViewProjection, vViewPosition and
//    vLightPosition itself, and binds base_Tex.
//**************************************************************//

//--------------------------------------------------------------//
// Textured Plastic
//--------------------------------------------------------------//
//--------------------------------------------------------------//
// Pass 0
//--------------------------------------------------------------//
string Textured_Plastic_Pass_0_Model : ModelData = "..\\..\\Media\\Models\\Sphere.3ds";

float4x4 matViewProjection;
float4 vViewPosition;
float4 vLightPosition;

struct VS_INPUT
{
   float4 Position : POSITION0;
   float3 Normal :   NORMAL0;
   float2 Texcoord : TEXCOORD0;

};

struct VS_OUTPUT
{
   float4 Position :   POSITION0;
   float2 Texcoord :   TEXCOORD0;
   float3 Normal :     TEXCOORD1;
   float3 LightDir :   TEXCOORD2;
   float3 ViewDir :    TEXCOORD3;

};

VS_OUTPUT Textured_Plastic_Pass_0_Vertex_Shader_vs_main( VS_INPUT Input )
{
   VS_OUTPUT Output;

   Output.Position = mul( Input.Position, matViewProjection );
   Output.Texcoord = Input.Texcoord;
   Output.Normal   = Input.Normal;
   Output.LightDir = vLightPosition.xyz - Input.Position.xyz;
   Output.ViewDir  = vViewPosition.xyz - Input.Position.xyz;

   return( Output );

}



float4 vSpecularColor
<
   string UIName = "vSpecularColor";
   string UIWidget = "Color";
   bool UIVisible =  true;
> = float4( 1.00, 1.00, 1.00, 1.00 );
float4 vAmbient
<
   string UIName = "vAmbient";
   string UIWidget = "Color";
   bool UIVisible =  true;
> = float4( 0.15, 0.15, 0.18, 1.00 );
float fSpecularPower
<
   string UIName = "fSpecularPower";
   string UIWidget = "Numeric";
   bool UIVisible =  true;
   float UIMin = 1.00;
   float UIMax = 100.00;
> = float( 32.00 );
texture base_Tex
<
   string ResourceName = "..\\..\\Media\\Textures\\Fieldstone.tga";
>;
sampler2D baseMap = sampler_state
{
   Texture = (base_Tex);
   ADDRESSU = WRAP;
   ADDRESSV = WRAP;
   MINFILTER = LINEAR;
   MAGFILTER = LINEAR;
   MIPFILTER = LINEAR;
};

struct PS_INPUT
{
   float2 Texcoord :   TEXCOORD0;
   float3 Normal :     TEXCOORD1;
   float3 LightDir :   TEXCOORD2;
   float3 ViewDir :    TEXCOORD3;

};

float4 Textured_Plastic_Pass_0_Pixel_Shader_ps_main( PS_INPUT Input ) : COLOR0
{
   float3 vN        = normalize( Input.Normal );
   float3 vL        = normalize( Input.LightDir );
   float3 vH        = normalize( vL + normalize( Input.ViewDir ) );

   // Plastic: the texture takes the diffuse light, the highlight stays white.
   float  fDiffuse  = saturate( dot( vN, vL ) );
   float  fSpecular = pow( saturate( dot( vN, vH ) ), fSpecularPower ) * step( 0.0f, dot( vN, vL ) );
   float4 vBase     = tex2D( baseMap, Input.Texcoord );

   float3 vColor    = vBase.rgb * ( vAmbient.rgb + fDiffuse ) + vSpecularColor.rgb * fSpecular;
   return( float4( saturate( vColor ), vBase.a ) );

}



//--------------------------------------------------------------//
// Technique Section for Textured Plastic
//--------------------------------------------------------------//
technique Textured_Plastic
{
   pass Pass_0
   {
      VertexShader = compile vs_1_1 Textured_Plastic_Pass_0_Vertex_Shader_vs_main();
      PixelShader = compile ps_2_0 Textured_Plastic_Pass_0_Pixel_Shader_ps_main();
   }

}
