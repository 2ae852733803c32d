/*********************************************************************
nvidia-post-scanlines.fx

% An old-monitor look as a post process: the scene texture, split into
% red, green and blue sub-pixel columns, darkened on every other line and
% bent slightly at the edges. The host renders the scene into SceneTexture
% and tells the effect the viewport's size in pixels.

keywords: image_processing
*********************************************************************/

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=Main;";
> = 0.8;

float2 ViewportPixelSize : VIEWPORTPIXELSIZE <
    string UIName = "Screen Size";
    string UIWidget = "None";
>;

float4 ClearColor <
    string UIWidget = "color";
    string UIName = "Background";
> = {0, 0, 0, 0};

float LineDarkness <
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.05;
    string UIName = "Scanline Darkness";
> = 0.45;

float Curvature <
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 0.3;
    float UIStep = 0.01;
    string UIName = "Screen Curvature";
> = 0.08;

texture SceneTexture : RENDERCOLORTARGET <
    float2 ViewPortRatio = {1.0, 1.0};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D SceneSampler = sampler_state {
    Texture = <SceneTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Point;
    AddressU = Clamp;
    AddressV = Clamp;
};

struct QuadVertexOutput {
    float4 Position : POSITION;
    float2 UV : TEXCOORD0;
};

// The host draws a quad with corners at -1..1 and UVs 0..1.
QuadVertexOutput ScreenQuadVS(float3 Position : POSITION, float3 TexCoord : TEXCOORD0)
{
    QuadVertexOutput OUT;
    OUT.Position = float4(Position, 1);
    OUT.UV = TexCoord.xy;
    return OUT;
}

float4 scanlinesPS(QuadVertexOutput IN) : COLOR
{
    // Bend the picture outwards, more at the corners.
    float2 centred = IN.UV * 2 - 1;
    float2 bent = centred * (1 + Curvature * dot(centred, centred));
    float2 uv = bent * 0.5 + 0.5;
    float inside = all(abs(bent) <= 1) ? 1.0 : 0.0;

    float3 scene = tex2D(SceneSampler, uv).rgb;
    float2 pixel = uv * ViewportPixelSize;
    float column = fmod(floor(pixel.x), 3);
    float3 mask = column < 1 ? float3(1, 0.6, 0.6) : (column < 2 ? float3(0.6, 1, 0.6) : float3(0.6, 0.6, 1));
    float scan = fmod(floor(pixel.y), 2) < 1 ? 1.0 : 1.0 - LineDarkness;

    return float4(scene * mask * scan * inside, 1);
}

technique Main <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "ClearSetColor=ClearColor;"
        "Clear=Color;"
        "ScriptExternal=color;"
        "Pass=p0;";
> {
    pass p0 <
        string Script = "RenderColorTarget0=; Draw=Buffer;";
    > {
        VertexShader = compile vs_2_0 ScreenQuadVS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
        PixelShader = compile ps_2_a scanlinesPS();
    }
}
