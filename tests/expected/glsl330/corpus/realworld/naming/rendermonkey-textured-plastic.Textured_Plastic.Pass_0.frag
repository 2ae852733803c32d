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

struct PS_INPUT
{
    vec2 Texcoord;
    vec3 Normal;
    vec3 LightDir;
    vec3 ViewDir;
};

uniform vec4 vSpecularColor;
uniform vec4 vAmbient;
uniform float fSpecularPower;
uniform sampler2D baseMap;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
in vec3 v_TEXCOORD3;
layout(location = 0) out vec4 o_COLOR0;

#line 99 0
vec4 Textured_Plastic_Pass_0_Pixel_Shader_ps_main(PS_INPUT Input)
{
#line 101 0
    vec3 vN = fx_normalize(Input.Normal);
#line 102 0
    vec3 vL = fx_normalize(Input.LightDir);
#line 103 0
    vec3 vH = fx_normalize(vL + fx_normalize(Input.ViewDir));
#line 106 0
    float fDiffuse = fx_saturate(dot(vN, vL));
#line 107 0
    float fSpecular = fx_pow(fx_saturate(dot(vN, vH)), fSpecularPower) * step(0.0, dot(vN, vL));
#line 108 0
    vec4 vBase = texture(baseMap, Input.Texcoord);
#line 110 0
    vec3 vColor = vBase.rgb * (vAmbient.rgb + vec3(fDiffuse)) + vSpecularColor.rgb * vec3(fSpecular);
#line 111 0
    return vec4(fx_saturate(vColor), vBase.a);
}

void main()
{
    PS_INPUT fx_arg0;
    fx_arg0.Texcoord = v_TEXCOORD0;
    fx_arg0.Normal = v_TEXCOORD1;
    fx_arg0.LightDir = v_TEXCOORD2;
    fx_arg0.ViewDir = v_TEXCOORD3;
    vec4 fx_result = Textured_Plastic_Pass_0_Pixel_Shader_ps_main(fx_arg0);
    o_COLOR0 = fx_result;
}
