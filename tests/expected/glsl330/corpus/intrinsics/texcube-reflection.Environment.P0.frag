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
vec4 fx_texCUBElod(samplerCube s, vec4 t) { return textureLod(s, t.xyz, t.w); }
vec4 fx_texCUBEbias(samplerCube s, vec4 t) { return texture(s, t.xyz, t.w); }

uniform float FresnelPower;
uniform samplerCube EnvironmentSampler;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 35 0
vec4 EnvPS(vec3 normal, vec3 toEye)
{
#line 37 0
    vec3 n = fx_normalize(normal);
#line 38 0
    vec3 v = fx_normalize(toEye);
#line 39 0
    vec3 r = reflect(-v, n);
#line 40 0
    float fresnel = fx_pow(1.0 - fx_saturate(dot(n, v)), FresnelPower);
#line 41 0
    vec4 env = texture(EnvironmentSampler, r);
#line 42 0
    vec4 blurred = fx_texCUBElod(EnvironmentSampler, vec4(r, 4.0));
#line 43 0
    vec4 biased = fx_texCUBEbias(EnvironmentSampler, vec4(r, 1.0));
#line 44 0
    return mix(blurred, env, vec4(fresnel)) * vec4(0.75) + biased * vec4(0.25);
}

void main()
{
    vec3 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = EnvPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
