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

struct vertexOutput
{
    vec4 HPosition;
    vec3 WorldNormal;
    vec3 WorldView;
};

uniform vec3 BaseColor;
uniform float FresnelMin;
uniform samplerCube EnvSampler;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 74 0
vec4 fresnelPS(vertexOutput IN)
{
#line 76 0
    vec3 Nn = fx_normalize(IN.WorldNormal);
#line 77 0
    vec3 Vn = fx_normalize(IN.WorldView);
#line 78 0
    vec3 R = reflect(-Vn, Nn);
#line 79 0
    float facing = 1.0 - fx_saturate(dot(Nn, Vn));
#line 80 0
    float fresnel = FresnelMin + (1.0 - FresnelMin) * fx_pow(facing, 5.0);
#line 81 0
    vec3 reflection = texture(EnvSampler, R).rgb;
#line 82 0
    return vec4(mix(BaseColor, reflection, vec3(fx_saturate(fresnel + 0.35))), 1);
}

void main()
{
    vertexOutput fx_arg0;
    fx_arg0.HPosition = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.WorldNormal = v_TEXCOORD0;
    fx_arg0.WorldView = v_TEXCOORD1;
    vec4 fx_result = fresnelPS(fx_arg0);
    o_COLOR0 = fx_result;
}
