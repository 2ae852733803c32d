#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_pow(float x, float y) { return isnan(x) || isnan(y) || x < 0.0 ? uintBitsToFloat(0x7fc00000u) : y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : uintBitsToFloat(0x7f800000u)) : pow(x, y); }
vec2 fx_pow(vec2 x, vec2 y) { return vec2(fx_pow(x.x, y.x), fx_pow(x.y, y.y)); }
vec3 fx_pow(vec3 x, vec3 y) { return vec3(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z)); }
vec4 fx_pow(vec4 x, vec4 y) { return vec4(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z), fx_pow(x.w, y.w)); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform vec3 g_LightDir;
uniform float g_fReflectivity;
uniform sampler2D g_samDiffuse;
uniform samplerCube g_samEnvMap;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 61 0
vec4 EnvMapPS(vec2 Tex, vec3 Normal, vec3 ToEye)
{
#line 65 0
    vec3 vN = fx_normalize(Normal);
#line 66 0
    vec3 vE = fx_normalize(ToEye);
#line 69 0
    vec3 vR = vec3(2.0 * dot(vE, vN)) * vN - vE;
#line 70 0
    vec4 vEnv = texture(g_samEnvMap, vR);
#line 72 0
    float fDiffuse = fx_saturate(dot(vN, g_LightDir)) * 0.7 + 0.3;
#line 73 0
    vec4 vBase = texture(g_samDiffuse, Tex) * vec4(fDiffuse);
#line 75 0
    float fFresnel = g_fReflectivity + (1.0 - g_fReflectivity) * fx_pow(1.0 - fx_saturate(dot(vN, vE)), 4.0);
#line 76 0
    return vec4(mix(vBase.rgb, vEnv.rgb, vec3(fFresnel)), 1);
}

void main()
{
    vec2 fx_arg0;
    vec3 fx_arg1;
    vec3 fx_arg2;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    fx_arg2 = v_TEXCOORD2;
    vec4 fx_result = EnvMapPS(fx_arg0, fx_arg1, fx_arg2);
    o_COLOR0 = fx_result;
}
