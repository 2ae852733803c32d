#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform vec3 gLightVecW;

in vec3 v_TEXCOORD0;
in float v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 48 0
vec4 DisplacePS(vec3 normalW, float height)
{
#line 50 0
    vec3 deep = vec3(0.05, 0.15, 0.45);
#line 51 0
    vec3 sand = vec3(0.8, 0.72, 0.5);
#line 52 0
    vec3 grass = vec3(0.25, 0.55, 0.2);
#line 53 0
    vec3 snow = vec3(0.95, 0.95, 0.97);
#line 55 0
    vec3 ground = mix(deep, sand, vec3(fx_saturate(height * 4.0)));
#line 56 0
    ground = mix(ground, grass, vec3(fx_saturate(height * 4.0 - 1.0)));
#line 57 0
    ground = mix(ground, snow, vec3(fx_saturate(height * 4.0 - 2.5)));
#line 59 0
    float s = max(dot(-fx_normalize(gLightVecW), fx_normalize(normalW)), 0.0);
#line 60 0
    return vec4(ground * vec3(0.3 + 0.7 * s), 1.0);
}

void main()
{
    vec3 fx_arg0;
    float fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = DisplacePS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
