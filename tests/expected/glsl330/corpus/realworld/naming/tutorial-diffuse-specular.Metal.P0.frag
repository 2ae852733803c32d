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

struct VS_OUTPUT
{
    vec4 Pos;
    vec3 Normal;
    vec3 ToEye;
};

uniform vec4 vecLightDir;
uniform vec4 MetalColor;
uniform vec4 SheenColor;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 36 0
vec4 PS_Metal(VS_OUTPUT In)
{
#line 38 0
    vec3 N = fx_normalize(In.Normal);
#line 39 0
    vec3 L = fx_normalize(vecLightDir.xyz);
#line 40 0
    vec3 H = fx_normalize(L + fx_normalize(In.ToEye));
#line 42 0
    float NdotL = dot(N, L);
#line 43 0
    float NdotH = fx_saturate(dot(N, H));
#line 44 0
    float Facing = step(0.0, NdotL);
#line 46 0
    vec3 Diffuse = MetalColor.rgb * vec3(fx_saturate(NdotL)) * vec3(0.6);
#line 47 0
    vec3 Highlight = MetalColor.rgb * vec3(fx_pow(NdotH, 60.0)) * vec3(1.5) * vec3(Facing);
#line 48 0
    vec3 Sheen = SheenColor.rgb * vec3(fx_pow(NdotH, 6.0)) * vec3(Facing);
#line 50 0
    return vec4(Diffuse + Highlight + Sheen + MetalColor.rgb * vec3(0.08), 1);
}

void main()
{
    VS_OUTPUT fx_arg0;
    fx_arg0.Pos = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Normal = v_TEXCOORD0;
    fx_arg0.ToEye = v_TEXCOORD1;
    vec4 fx_result = PS_Metal(fx_arg0);
    o_COLOR0 = fx_result;
}
