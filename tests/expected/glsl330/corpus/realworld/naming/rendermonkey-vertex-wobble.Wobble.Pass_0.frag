#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct PS_INPUT
{
    vec3 Normal;
    vec3 ViewDir;
    float Phase;
};

uniform vec4 vCrestColor;
uniform vec4 vTroughColor;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in float v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 104 0
vec4 Effects_Wobble_Pass_0_Pixel_Shader_ps_main(PS_INPUT Input)
{
#line 106 0
    vec3 vN = fx_normalize(Input.Normal);
#line 107 0
    vec3 vV = fx_normalize(Input.ViewDir);
#line 108 0
    float fFacing = fx_saturate(dot(vN, vV));
#line 109 0
    vec4 vColor = mix(vTroughColor, vCrestColor, vec4(Input.Phase * 0.5 + 0.5));
#line 111 0
    return vec4(vColor.rgb * vec3(0.35 + 0.65 * fFacing), 1.0);
}

void main()
{
    PS_INPUT fx_arg0;
    fx_arg0.Normal = v_TEXCOORD0;
    fx_arg0.ViewDir = v_TEXCOORD1;
    fx_arg0.Phase = v_TEXCOORD2;
    vec4 fx_result = Effects_Wobble_Pass_0_Pixel_Shader_ps_main(fx_arg0);
    o_COLOR0 = fx_result;
}
