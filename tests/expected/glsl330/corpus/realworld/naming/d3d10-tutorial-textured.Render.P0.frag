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
    vec4 Pos;
    vec3 Norm;
    vec2 Tex;
};

uniform vec4 vLightDir;
uniform vec4 vLightColor;
uniform vec4 vMeshColor;
uniform sampler2D fx_txDiffuse_samLinear;

in vec3 v_TEXCOORD0;
in vec2 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 71 0
vec4 PS(PS_INPUT input_)
{
#line 73 0
    vec3 normal = fx_normalize(input_.Norm);
#line 74 0
    float diffuse = fx_saturate(dot(normal, vLightDir.xyz));
#line 75 0
    vec3 light = vLightColor.rgb * vec3(diffuse) + vec3(0.2);
#line 76 0
    return vec4(texture(fx_txDiffuse_samLinear, input_.Tex).rgb * vMeshColor.rgb * light, 1);
}

void main()
{
    PS_INPUT fx_arg0;
    fx_arg0.Pos = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Norm = v_TEXCOORD0;
    fx_arg0.Tex = v_TEXCOORD1;
    vec4 fx_result = PS(fx_arg0);
    o_COLOR0 = fx_result;
}
