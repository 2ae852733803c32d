/*********************************************************************
fxcomposer-textured-resourcename.fx

% A textured surface with wrapped diffuse, as FX Composer 2 writes a new
% material: the texture names its default image in ResourceName (which
% the host loads; the file is not beside this one), the transforms use
% the Xf suffix of the shader library.

keywords: material texture
*********************************************************************/

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Main;";
> = 0.8;

float4x4 WorldITXf : WorldInverseTranspose < string UIWidget = "None"; >;
float4x4 WvpXf : WorldViewProjection < string UIWidget = "None"; >;
float4x4 WorldXf : World < string UIWidget = "None"; >;
float4x4 ViewIXf : ViewInverse < string UIWidget = "None"; >;

float3 Lamp0Dir : Direction <
    string Object = "DirectionalLight0";
    string UIName = "Lamp 0 Direction";
    string Space = "World";
>;

float Wrap <
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.05;
    string UIName = "Diffuse Wrap";
> = 0.4;

texture ColorTexture <
    string ResourceName = "default_color.dds";
    string UIName = "Diffuse Texture";
    string ResourceType = "2D";
>;

sampler2D ColorSampler = sampler_state {
    Texture = <ColorTexture>;
#if DIRECT3D_VERSION >= 0xa00
    Filter = MIN_MAG_MIP_LINEAR;
#else /* DIRECT3D_VERSION < 0xa00 */
    MinFilter = Linear;
    MipFilter = Linear;
    MagFilter = Linear;
#endif /* DIRECT3D_VERSION */
    AddressU = Wrap;
    AddressV = Wrap;
};

struct appdata {
    float3 Position : POSITION;
    float4 UV : TEXCOORD0;
    float4 Normal : NORMAL;
};

struct vertexOutput {
    float4 HPosition : POSITION;
    float2 UV : TEXCOORD0;
    float3 WorldNormal : TEXCOORD1;
    float3 WorldView : TEXCOORD2;
};

vertexOutput std_VS(appdata IN)
{
    vertexOutput OUT = (vertexOutput)0;
    float4 Po = float4(IN.Position.xyz, 1);
    OUT.HPosition = mul(Po, WvpXf);
    OUT.WorldNormal = mul(IN.Normal, WorldITXf).xyz;
    OUT.WorldView = normalize(ViewIXf[3].xyz - mul(Po, WorldXf).xyz);
    OUT.UV = IN.UV.xy;
    return OUT;
}

float4 std_PS(vertexOutput IN) : COLOR
{
    float3 Nn = normalize(IN.WorldNormal);
    float3 Ln = -normalize(Lamp0Dir);
    float wrapped = saturate((dot(Nn, Ln) + Wrap) / (1 + Wrap));
    float rim = pow(1 - saturate(dot(Nn, normalize(IN.WorldView))), 3) * 0.25;
    float3 texel = tex2D(ColorSampler, IN.UV).rgb;
    return float4(texel * wrapped + rim, 1);
}

technique Main <
    string Script = "Pass=p0;";
> {
    pass p0 <
        string Script = "Draw=geometry;";
    > {
        VertexShader = compile vs_2_0 std_VS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        AlphaBlendEnable = false;
        CullMode = None;
        PixelShader = compile ps_2_0 std_PS();
    }
}
