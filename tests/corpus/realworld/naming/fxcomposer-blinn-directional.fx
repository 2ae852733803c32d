/*********************************************************************
fxcomposer-blinn-directional.fx

% Blinn-Phong under one directional lamp. Written in FX Composer 2 by
% hand: the names are the author's own, so only the SAS semantics and
% annotations say what the host should bind. The lamp colour and the
% glossiness are left for the host's property panel.

keywords: material classic
*********************************************************************/

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Blinn;";
> = 0.8;

float4x4 wvp : WorldViewProjection < string UIWidget = "None"; >;
float4x4 worldMatrix : World < string UIWidget = "None"; >;
float4x4 normalMatrix : WorldInverseTranspose < string UIWidget = "None"; >;
float4x4 viewInv : ViewInverse < string UIWidget = "None"; >;

float3 sunDir : Direction <
    string Object = "DirectionalLight0";
    string UIName = "Sun Direction";
    string Space = "World";
>;

float3 sunColor <
    string UIName = "Sun Color";
    string UIWidget = "Color";
>;

float glossiness <
    string UIName = "Glossiness";
    string UIWidget = "slider";
    float UIMin = 4.0;
    float UIMax = 96.0;
    float UIStep = 1.0;
>;

float3 paint <
    string UIName = "Paint";
    string UIWidget = "Color";
> = {0.15f, 0.35f, 0.75f};

struct a2v {
    float4 pos : POSITION;
    float3 nrm : NORMAL;
};

struct v2f {
    float4 hpos : POSITION;
    float3 nrm : TEXCOORD0;
    float3 eye : TEXCOORD1;
};

v2f blinnVS(a2v IN)
{
    v2f OUT;
    OUT.hpos = mul(IN.pos, wvp);
    OUT.nrm = mul(float4(IN.nrm, 0), normalMatrix).xyz;
    OUT.eye = viewInv[3].xyz - mul(IN.pos, worldMatrix).xyz;
    return OUT;
}

float4 blinnPS(v2f IN) : COLOR
{
    float3 n = normalize(IN.nrm);
    float3 l = -normalize(sunDir);
    float3 h = normalize(l + normalize(IN.eye));
    float diffuse = saturate(dot(n, l));
    float specular = pow(saturate(dot(n, h)), glossiness) * (diffuse > 0);
    float3 sky = lerp(float3(0.05, 0.04, 0.03), float3(0.10, 0.12, 0.16), n.y * 0.5 + 0.5);
    return float4(paint * (diffuse * sunColor + sky) + specular * sunColor, 1);
}

technique Blinn <
    string Script = "Pass=p0;";
> {
    pass p0 <
        string Script = "Draw=geometry;";
    > {
        VertexShader = compile vs_2_0 blinnVS();
        ZEnable = true;
        ZWriteEnable = true;
        CullMode = None;
        PixelShader = compile ps_2_0 blinnPS();
    }
}
