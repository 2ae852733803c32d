/*********************************************************************
fxcomposer-fresnel-cube.fx

% Chrome-like reflection of an environment cube with Schlick's Fresnel
% term: grazing angles reflect more. The cube map is the host's: its
% ResourceName is only the default FX Composer offers.

keywords: material environment
*********************************************************************/

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Fresnel;";
> = 0.8;

float4x4 WorldITXf : WorldInverseTranspose < string UIWidget = "None"; >;
float4x4 WvpXf : WorldViewProjection < string UIWidget = "None"; >;
float4x4 WorldXf : World < string UIWidget = "None"; >;
float4x4 ViewIXf : ViewInverse < string UIWidget = "None"; >;

float3 BaseColor <
    string UIName = "Base Color";
    string UIWidget = "Color";
> = {0.08f, 0.08f, 0.1f};

float FresnelMin <
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
    string UIName = "Facing Reflectance";
> = 0.15;

texture EnvTexture : ENVIRONMENT <
    string ResourceName = "default_reflection.dds";
    string UIName = "Environment";
    string ResourceType = "Cube";
>;

samplerCUBE EnvSampler = sampler_state {
    Texture = <EnvTexture>;
    MinFilter = Linear;
    MipFilter = Linear;
    MagFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
    AddressW = Clamp;
};

struct appdata {
    float3 Position : POSITION;
    float4 Normal : NORMAL;
};

struct vertexOutput {
    float4 HPosition : POSITION;
    float3 WorldNormal : TEXCOORD0;
    float3 WorldView : TEXCOORD1;
};

vertexOutput fresnelVS(appdata IN)
{
    vertexOutput OUT;
    float4 Po = float4(IN.Position.xyz, 1);
    OUT.HPosition = mul(Po, WvpXf);
    OUT.WorldNormal = mul(IN.Normal, WorldITXf).xyz;
    OUT.WorldView = ViewIXf[3].xyz - mul(Po, WorldXf).xyz;
    return OUT;
}

float4 fresnelPS(vertexOutput IN) : COLOR
{
    float3 Nn = normalize(IN.WorldNormal);
    float3 Vn = normalize(IN.WorldView);
    float3 R = reflect(-Vn, Nn);
    float facing = 1 - saturate(dot(Nn, Vn));
    float fresnel = FresnelMin + (1 - FresnelMin) * pow(facing, 5);
    float3 reflection = texCUBE(EnvSampler, R).rgb;
    return float4(lerp(BaseColor, reflection, saturate(fresnel + 0.35)), 1);
}

technique Fresnel <
    string Script = "Pass=p0;";
> {
    pass p0 <
        string Script = "Draw=geometry;";
    > {
        VertexShader = compile vs_2_0 fresnelVS();
        ZEnable = true;
        ZWriteEnable = true;
        CullMode = None;
        PixelShader = compile ps_2_0 fresnelPS();
    }
}
