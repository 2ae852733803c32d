/*********************************************************************
nvidia-plastic.fx

% Shiny plastic lit by one point lamp, in the layout of the NVIDIA shader
% library: the "Xf" transforms, Lamp0Pos and Lamp0Color bound to the
% scene's first point light by their Object annotations, and material
% tweakables with UI ranges. The lamp is the scene's: it has no value.

keywords: material classic
*********************************************************************/

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Main;";
> = 0.8;

//// UN-TWEAKABLES - AUTOMATICALLY-TRACKED TRANSFORMS ////////////////

float4x4 WorldITXf : WorldInverseTranspose < string UIWidget="None"; >;
float4x4 WvpXf : WorldViewProjection < string UIWidget="None"; >;
float4x4 WorldXf : World < string UIWidget="None"; >;
float4x4 ViewIXf : ViewInverse < string UIWidget="None"; >;

//// TWEAKABLE PARAMETERS ////////////////////

float3 Lamp0Pos : Position <
    string Object = "PointLight0";
    string UIName =  "Lamp 0 Position";
    string Space = "World";
>;

float3 Lamp0Color : Specular <
    string UIName =  "Lamp 0";
    string Object = "Pointlight0";
    string UIWidget = "Color";
>;

float3 AmbiColor : Ambient <
    string UIName =  "Ambient Light";
    string UIWidget = "Color";
> = {0.07f, 0.07f, 0.07f};

float3 SurfaceColor : DIFFUSE <
    string UIName =  "Surface";
    string UIWidget = "Color";
> = {0.1f, 0.6f, 0.25f};

float Ks <
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.05;
    string UIName =  "Specular";
> = 0.6;

float SpecExpon : SpecularPower <
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 128.0;
    float UIStep = 1.0;
    string UIName =  "Specular Exponent";
> = 48.0;

//////// CONNECTOR DATA STRUCTURES ///////////

struct appdata {
    float3 Position : POSITION;
    float4 Normal : NORMAL;
};

struct vertexOutput {
    float4 HPosition : POSITION;
    float3 LightVec : TEXCOORD0;
    float3 WorldNormal : TEXCOORD1;
    float3 WorldView : TEXCOORD2;
};

///////// VERTEX SHADING /////////////////////

vertexOutput plastic_VS(appdata IN)
{
    vertexOutput OUT = (vertexOutput)0;
    float4 Po = float4(IN.Position.xyz, 1);
    float3 Pw = mul(Po, WorldXf).xyz;
    OUT.WorldNormal = mul(IN.Normal, WorldITXf).xyz;
    OUT.LightVec = Lamp0Pos - Pw;
    OUT.WorldView = ViewIXf[3].xyz - Pw;
    OUT.HPosition = mul(Po, WvpXf);
    return OUT;
}

///////// PIXEL SHADING //////////////////////

float4 plastic_PS(vertexOutput IN) : COLOR
{
    float3 Nn = normalize(IN.WorldNormal);
    float3 Ln = normalize(IN.LightVec);
    float3 Vn = normalize(IN.WorldView);
    float3 Hn = normalize(Vn + Ln);
    float4 litV = lit(dot(Ln, Nn), dot(Hn, Nn), SpecExpon);
    float3 diffuse = SurfaceColor * (litV.y * Lamp0Color + AmbiColor);
    float3 specular = Ks * litV.z * Lamp0Color;
    return float4(diffuse + specular, 1);
}

///// TECHNIQUES /////////////////////////////

technique Main <
    string Script = "Pass=p0;";
> {
    pass p0 <
        string Script = "Draw=geometry;";
    > {
        VertexShader = compile vs_2_0 plastic_VS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        AlphaBlendEnable = false;
        CullMode = None;
        PixelShader = compile ps_2_a plastic_PS();
    }
}
