#version 330 core

float fx_pow(float x, float y) { return isnan(x) || isnan(y) || x < 0.0 ? uintBitsToFloat(0x7fc00000u) : y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : uintBitsToFloat(0x7f800000u)) : pow(x, y); }
vec2 fx_pow(vec2 x, vec2 y) { return vec2(fx_pow(x.x, y.x), fx_pow(x.y, y.y)); }
vec3 fx_pow(vec3 x, vec3 y) { return vec3(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z)); }
vec4 fx_pow(vec4 x, vec4 y) { return vec4(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z), fx_pow(x.w, y.w)); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }
vec4 fx_lit(float n_dot_l, float n_dot_h, float m) { return vec4(1.0, max(n_dot_l, 0.0), (n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : fx_pow(n_dot_h, m), 1.0); }

uniform vec3 LightDirection;
uniform vec3 EyeDirection;
uniform float SpecularPower;
uniform vec4 Attenuation;

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 13 0
vec4 LitPS(vec3 normal)
{
#line 15 0
    vec3 n = fx_normalize(normal);
#line 16 0
    vec3 h = fx_normalize(-LightDirection - EyeDirection);
#line 17 0
    vec4 coefficients = fx_lit(dot(n, -LightDirection), dot(n, h), SpecularPower);
#line 18 0
    vec4 distanceVector = vec4(1.0, vec4(4.0, 4.0, 4.0, 4.0).y * vec4(0.5, 0.5, 0.5, 0.5).y, vec4(4.0, 4.0, 4.0, 4.0).z, vec4(0.5, 0.5, 0.5, 0.5).w);
#line 19 0
    float falloff = 1.0 / dot(distanceVector, Attenuation);
#line 20 0
    return vec4(vec3((coefficients.y + coefficients.z) * falloff) * vec3(1.0, 1.0, 1.0), 1.0);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = LitPS(fx_arg0);
    o_COLOR0 = fx_result;
}
