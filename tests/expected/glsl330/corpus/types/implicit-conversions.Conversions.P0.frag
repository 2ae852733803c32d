#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform int Levels;
uniform bool Inverted;

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 15 0
vec4 ConvertPS(vec3 normal)
{
#line 17 0
    float levels = float(Levels);
#line 18 0
    float invert = float(Inverted);
#line 19 0
    vec4 splat = vec4(0.5);
#line 20 0
    vec3 truncated = splat.xyz;
#line 21 0
    float lit = fx_saturate(dot(fx_normalize(normal), vec3(0.0, 1.0, 0.0)));
#line 22 0
    lit = floor(lit * levels) / levels;
#line 23 0
    vec2 pair = vec2(lit);
#line 24 0
    return vec4(abs(vec3(invert) - truncated * vec3(lit)), pair.y);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ConvertPS(fx_arg0);
    o_COLOR0 = fx_result;
}
