#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct LightData
{
    vec3 Color;
    vec3 Direction;
};

uniform vec3 Ambient;
float Intensity = 0.8;

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 17 0
vec3 Shade(LightData light, vec3 normal)
{
#line 19 0
    return light.Color * vec3(fx_saturate(dot(normal, -light.Direction))) * vec3(Intensity);
}
#line 27 0
vec4 TypedefPS(vec3 normal)
{
#line 29 0
    LightData key;
#line 30 0
    key.Color = vec3(1.0, 0.9, 0.8);
#line 31 0
    key.Direction = fx_normalize(vec3(-1.0, -1.0, 0.5));
#line 32 0
    return vec4(Ambient + Shade(key, fx_normalize(normal)), 1.0);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = TypedefPS(fx_arg0);
    o_COLOR0 = fx_result;
}
