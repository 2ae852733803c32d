/*********************************************************************
nvidia-stripe-texture.fx

% Candy stripes without an image file: the stripe texture is filled by the
% texture shader its annotations name, as the shader library's procedural
% textures are. Its function gives a soft-edged stripe of Balance width in
% a repeating 0..1 ramp, and the surface wraps it diagonally.

keywords: material pattern virtual_machine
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

float3 Lamp0Dir : Direction <
    string Object = "DirectionalLight0";
    string UIName =  "Lamp 0 Direction";
    string Space = "World";
>;

float3 StripeColor <
    string UIName =  "Stripe";
    string UIWidget = "Color";
> = {0.9f, 0.1f, 0.15f};

float3 BaseColor <
    string UIName =  "Base";
    string UIWidget = "Color";
> = {0.95f, 0.93f, 0.9f};

float Repeats <
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 16.0;
    float UIStep = 1.0;
    string UIName =  "Stripes around";
> = 6.0;

#define STRIPE_TEX_SIZE 128

// The width of a stripe in its period; the texture function reads it.
static const float Balance = 0.4;

float4 make_stripe_tex(float2 Pos : POSITION, float2 Psize : PSIZE) : COLOR
{
    // Filtered across a texel, so the edge is smooth at the texture's size.
    float v = saturate((Pos.x - Balance) / Psize.x + 0.5);
    return float4(v.xxx, 1.0);
}

texture StripeTex <
    string ResourceType = "2D";
    string function = "make_stripe_tex";
    string UIWidget = "None";
    int width = STRIPE_TEX_SIZE;
    int height = 1;
>;

sampler2D StripeSampler = sampler_state {
    Texture = <StripeTex>;
    MinFilter = Linear;
    MipFilter = Linear;
    MagFilter = Linear;
    AddressU = Wrap;
    AddressV = Clamp;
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
};

vertexOutput stripes_VS(appdata IN)
{
    vertexOutput OUT = (vertexOutput)0;
    OUT.HPosition = mul(float4(IN.Position.xyz, 1), WvpXf);
    OUT.WorldNormal = mul(IN.Normal, WorldITXf).xyz;
    OUT.UV = float2((IN.UV.x + IN.UV.y) * Repeats, 0.5);
    return OUT;
}

float4 stripes_PS(vertexOutput IN) : COLOR
{
    float stripe = tex2D(StripeSampler, IN.UV).x;
    float3 albedo = lerp(StripeColor, BaseColor, stripe);
    float diffuse = saturate(dot(normalize(IN.WorldNormal), -normalize(Lamp0Dir))) * 0.75 + 0.25;
    return float4(albedo * diffuse, 1);
}

technique Main <
    string Script = "Pass=p0;";
> {
    pass p0 <
        string Script = "Draw=geometry;";
    > {
        VertexShader = compile vs_2_0 stripes_VS();
        ZEnable = true;
        ZWriteEnable = true;
        CullMode = None;
        PixelShader = compile ps_2_0 stripes_PS();
    }
}
