// glsl-port-instancing.fx
//
// The "asteroid field" instancing lab of an OpenGL course, ported to XNA:
// the rocks share one mesh and each copy's model matrix comes from an
// instance buffer, read as one matrix attribute (aInstanceMatrix, in four
// consecutive TEXCOORD slots from TEXCOORD1). The port kept the GLSL names
// of the camera uniforms.

uniform float4x4 view;
uniform float4x4 projection;

uniform float3 lightDir;

texture texture_diffuse1;
sampler2D diffuseSampler = sampler_state
{
    Texture = <texture_diffuse1>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

struct VertexIn
{
    float3 aPos : POSITION0;
    float3 aNormal : NORMAL0;
    float2 aTexCoords : TEXCOORD0;
    float4x4 aInstanceMatrix : TEXCOORD1;
};

struct VertexOut
{
    float4 Position : POSITION;
    float2 TexCoords : TEXCOORD0;
    float3 Normal : TEXCOORD1;
    float Dust : TEXCOORD2;
};

VertexOut vert(VertexIn v)
{
    VertexOut o;
    float4 world = mul(float4(v.aPos, 1.0), v.aInstanceMatrix);
    float4 eye = mul(world, view);
    o.Position = mul(eye, projection);
    o.Normal = mul(v.aNormal, (float3x3)v.aInstanceMatrix);
    o.TexCoords = v.aTexCoords;
    // Far rocks fade into the dust of the field.
    o.Dust = saturate(-eye.z / 30.0);
    return o;
}

float4 frag(VertexOut i) : COLOR0
{
    float3 rock = tex2D(diffuseSampler, i.TexCoords).rgb;
    float light = max(dot(normalize(i.Normal), -normalize(lightDir)), 0.0) * 0.85 + 0.15;
    float3 dust = float3(0.35, 0.3, 0.28);
    return float4(lerp(rock * light, dust, i.Dust), 1.0);
}

technique Instanced
{
    pass P0
    {
        VertexShader = compile vs_3_0 vert();
        PixelShader = compile ps_3_0 frag();
    }
}
