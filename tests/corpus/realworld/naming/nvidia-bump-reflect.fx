/*********************************************************************
nvidia-bump-reflect.fx

% A bumpy, reflective surface: the normal map tilts the normal in the
% tangent frame the model supplies, and the tilted normal both lights the
% surface and bends the reflection of the environment cube. Both maps are
% the host's; their ResourceNames are only FX Composer's defaults.

keywords: material bumpmap environment
*********************************************************************/

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Main;";
> = 0.8;

float4x4 WorldITXf : WorldInverseTranspose < string UIWidget="None"; >;
float4x4 WvpXf : WorldViewProjection < string UIWidget="None"; >;
float4x4 WorldXf : World < string UIWidget="None"; >;
float4x4 ViewIXf : ViewInverse < string UIWidget="None"; >;

float3 Lamp0Dir : Direction <
    string Object = "DirectionalLight0";
    string UIName =  "Lamp 0 Direction";
    string Space = "World";
>;

float3 SurfaceColor : DIFFUSE <
    string UIName =  "Surface";
    string UIWidget = "Color";
> = {0.55f, 0.5f, 0.45f};

float Bump <
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 3.0;
    float UIStep = 0.01;
    string UIName =  "Bumpiness";
> = 1.0;

float Kr <
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
    string UIName =  "Reflection Strength";
> = 0.45;

texture NormalTexture <
    string ResourceName = "default_bump_normal.dds";
    string UIName =  "Normal-Map Texture";
    string ResourceType = "2D";
>;

sampler2D NormalSampler = sampler_state {
    Texture = <NormalTexture>;
    MinFilter = Linear;
    MipFilter = Linear;
    MagFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

texture EnvTexture : ENVIRONMENT <
    string ResourceName = "default_reflection.dds";
    string UIName =  "Environment";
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
    float4 UV : TEXCOORD0;
    float4 Normal : NORMAL;
    float4 Tangent : TANGENT0;
    float4 Binormal : BINORMAL0;
};

struct vertexOutput {
    float4 HPosition : POSITION;
    float2 UV : TEXCOORD0;
    float3 WorldNormal : TEXCOORD1;
    float3 WorldTangent : TEXCOORD2;
    float3 WorldBinormal : TEXCOORD3;
    float3 WorldView : TEXCOORD4;
};

vertexOutput bumpReflect_VS(appdata IN)
{
    vertexOutput OUT = (vertexOutput)0;
    float4 Po = float4(IN.Position.xyz, 1);
    OUT.WorldNormal = mul(IN.Normal, WorldITXf).xyz;
    OUT.WorldTangent = mul(IN.Tangent, WorldITXf).xyz;
    OUT.WorldBinormal = mul(IN.Binormal, WorldITXf).xyz;
    OUT.WorldView = ViewIXf[3].xyz - mul(Po, WorldXf).xyz;
    OUT.UV = IN.UV.xy * 2;
    OUT.HPosition = mul(Po, WvpXf);
    return OUT;
}

float4 bumpReflect_PS(vertexOutput IN) : COLOR
{
    float3 Nn = normalize(IN.WorldNormal);
    float3 Tn = normalize(IN.WorldTangent);
    float3 Bn = normalize(IN.WorldBinormal);
    float3 bump = Bump * (tex2D(NormalSampler, IN.UV).xyz - 0.5);
    Nn = normalize(Nn + bump.x * Tn + bump.y * Bn);

    float3 Vn = normalize(IN.WorldView);
    float3 reflection = texCUBE(EnvSampler, reflect(-Vn, Nn)).rgb;
    float diffuse = saturate(dot(Nn, -normalize(Lamp0Dir))) * 0.8 + 0.2;
    return float4(SurfaceColor * diffuse + Kr * reflection, 1);
}

technique Main <
    string Script = "Pass=p0;";
> {
    pass p0 <
        string Script = "Draw=geometry;";
    > {
        VertexShader = compile vs_2_0 bumpReflect_VS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        AlphaBlendEnable = false;
        CullMode = None;
        PixelShader = compile ps_2_a bumpReflect_PS();
    }
}
