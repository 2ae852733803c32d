#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VS_OUTPUT
{
    vec4 Position;
    vec4 Diffuse;
    vec2 TextureUV;
};

uniform mat4 g_mWorld;
uniform mat4 g_mWorldViewProjection;
uniform float g_fTime;
uniform vec3 g_LightDir;
uniform vec4 g_LightDiffuse;
uniform vec4 g_MaterialAmbientColor;
uniform vec4 g_MaterialDiffuseColor;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec4 v_COLOR0;
out vec2 v_TEXCOORD0;

#line 48 0
VS_OUTPUT SceneVS(vec4 vPos, vec3 vNormal, vec2 vTexCoord0, bool bTexture, bool bPulse)
{
#line 54 0
    VS_OUTPUT Output;
#line 56 0
    float fSwell = bPulse ? 0.03 * (1.0 + sin(g_fTime * 2.0)) : 0.0;
#line 57 0
    vec4 vObjectPos = vec4(vPos.xyz + vNormal * vec3(fSwell), 1.0);
#line 58 0
    Output.Position = g_mWorldViewProjection * vObjectPos;
#line 60 0
    vec3 vWorldNormal = fx_normalize(mat3(g_mWorld) * vNormal);
#line 61 0
    float fLambert = max(0.0, dot(vWorldNormal, g_LightDir));
#line 62 0
    Output.Diffuse = vec4(g_MaterialAmbientColor.rgb + g_MaterialDiffuseColor.rgb * g_LightDiffuse.rgb * vec3(fLambert), 1);
#line 64 0
    Output.TextureUV = bTexture ? vTexCoord0 : vec2(0, 0);
#line 65 0
    return Output;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    bool fx_arg3;
    bool fx_arg4;
    fx_arg3 = true;
    fx_arg4 = true;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    VS_OUTPUT fx_result = SceneVS(fx_arg0, fx_arg1, fx_arg2, fx_arg3, fx_arg4);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Diffuse;
    v_TEXCOORD0 = fx_result.TextureUV;
}
