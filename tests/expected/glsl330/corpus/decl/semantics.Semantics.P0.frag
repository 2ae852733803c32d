#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform float Time;

in vec4 v_COLOR0;
in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 21 0
vec4 SemanticPS(vec4 color, vec3 normal, vec3 view)
{
#line 24 0
    float rim = 1.0 - fx_saturate(dot(fx_normalize(normal), fx_normalize(view)));
#line 25 0
    return color * vec4(0.75 + 0.25 * sin(Time)) + vec4(rim);
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec3 fx_arg2;
    fx_arg0 = v_COLOR0;
    fx_arg1 = v_TEXCOORD0;
    fx_arg2 = v_TEXCOORD1;
    vec4 fx_result = SemanticPS(fx_arg0, fx_arg1, fx_arg2);
    o_COLOR0 = fx_result;
}
