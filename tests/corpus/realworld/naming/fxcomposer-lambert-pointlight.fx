/*********************************************************************
fxcomposer-lambert-pointlight.fx

% Diffuse and a soft specular from one point lamp, in the FX Composer 1
% layout: the host binds the transforms by their SAS semantics and the
% lamp by its Object annotation, so none of them has a value here.

keywords: material classic
*********************************************************************/

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Lambert;";
> = 0.8;

//////////////////////////////////////////////// untweakables ////

float4x4 WorldViewProj : WorldViewProjection < string UIWidget = "None"; >;
float4x4 WorldIT : WorldInverseTranspose < string UIWidget = "None"; >;
float4x4 World : World < string UIWidget = "None"; >;
float4x4 ViewInverse : ViewInverse < string UIWidget = "None"; >;

//////////////////////////////////////////////// tweakables ////

float3 LightPos : Position <
    string Object = "PointLight0";
    string UIName = "Lamp Position";
    string Space = "World";
>;

float4 LightColor : Diffuse <
    string Object = "PointLight0";
    string UIName = "Lamp Color";
    string UIWidget = "Color";
>;

float4 SurfColor : Diffuse <
    string UIName = "Surface";
    string UIWidget = "Color";
> = {0.8f, 0.55f, 0.35f, 1.0f};

float4 AmbiColor : Ambient <
    string UIName = "Ambient";
    string UIWidget = "Color";
> = {0.1f, 0.1f, 0.12f, 1.0f};

float SpecExpon : SpecularPower <
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 128.0;
    float UIStep = 1.0;
    string UIName = "Specular Power";
> = 24.0;

//////////////////////////////////////////////// structures ////

struct appdata {
    float3 Position : POSITION;
    float4 Normal : NORMAL;
};

struct vertexOutput {
    float4 HPosition : POSITION;
    float3 WorldNormal : TEXCOORD0;
    float3 LightVec : TEXCOORD1;
    float3 WorldView : TEXCOORD2;
};

//////////////////////////////////////////////// shaders ////

vertexOutput lambertVS(appdata IN)
{
    vertexOutput OUT;
    float4 Po = float4(IN.Position.xyz, 1.0);
    float3 Pw = mul(Po, World).xyz;
    OUT.HPosition = mul(Po, WorldViewProj);
    OUT.WorldNormal = mul(IN.Normal, WorldIT).xyz;
    OUT.LightVec = LightPos - Pw;
    OUT.WorldView = ViewInverse[3].xyz - Pw;
    return OUT;
}

float4 lambertPS(vertexOutput IN) : COLOR
{
    float3 Nn = normalize(IN.WorldNormal);
    float3 Ln = normalize(IN.LightVec);
    float3 Vn = normalize(IN.WorldView);
    float3 Hn = normalize(Vn + Ln);
    float4 lighting = lit(dot(Ln, Nn), dot(Hn, Nn), SpecExpon);
    float3 diffuse = SurfColor.rgb * (lighting.y * LightColor.rgb + AmbiColor.rgb);
    float3 specular = 0.3 * lighting.z * LightColor.rgb;
    return float4(diffuse + specular, 1.0);
}

//////////////////////////////////////////////// techniques ////

technique Lambert <
    string Script = "Pass=p0;";
> {
    pass p0 <
        string Script = "Draw=geometry;";
    > {
        VertexShader = compile vs_2_0 lambertVS();
        ZEnable = true;
        ZWriteEnable = true;
        CullMode = None;
        PixelShader = compile ps_2_0 lambertPS();
    }
}
