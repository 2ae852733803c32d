// glsl-port-camel-uniforms.fx
//
// A hemisphere-lit, toon-banded material from a course framework that
// names every uniform with a "u" prefix in camel case, as its GLSL shaders
// did: uModelViewProjection, uModelMatrix, uNormalMatrix (the 3x3 inverse
// transpose of the model matrix), uLightDirection, uCameraPosition. The
// framework uploads all of them each draw.

float4x4 uModelViewProjection;
float4x4 uModelMatrix;
float3x3 uNormalMatrix;
float3 uLightDirection;
float3 uCameraPosition;

float4 uBaseColor = float4(0.85, 0.35, 0.3, 1.0);
float uBands = 4.0;

struct Attributes
{
    float4 position : POSITION;
    float3 normal : NORMAL;
};

struct Varyings
{
    float4 position : POSITION;
    float3 worldNormal : TEXCOORD0;
    float3 toCamera : TEXCOORD1;
};

Varyings vertexMain(Attributes a)
{
    Varyings v;
    v.position = mul(a.position, uModelViewProjection);
    v.worldNormal = mul(a.normal, uNormalMatrix);
    v.toCamera = uCameraPosition - mul(a.position, uModelMatrix).xyz;
    return v;
}

float4 fragmentMain(Varyings v) : COLOR0
{
    float3 n = normalize(v.worldNormal);
    float lambert = saturate(dot(n, -normalize(uLightDirection)));
    float banded = floor(lambert * uBands + 0.5) / uBands;

    // Sky above, ground below, and an outline where the surface turns away.
    float3 hemisphere = lerp(float3(0.25, 0.2, 0.15), float3(0.55, 0.65, 0.8), n.y * 0.5 + 0.5);
    float edge = saturate(dot(n, normalize(v.toCamera)));
    float outline = edge < 0.25 ? 0.15 : 1.0;

    return float4(uBaseColor.rgb * (banded * 0.8 + hemisphere * 0.4) * outline, 1.0);
}

technique Toon
{
    pass P0
    {
        VertexShader = compile vs_2_0 vertexMain();
        PixelShader = compile ps_2_0 fragmentMain();
    }
}
