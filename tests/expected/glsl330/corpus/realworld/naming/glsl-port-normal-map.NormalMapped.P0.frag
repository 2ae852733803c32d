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

struct v_varyings
{
    vec4 position;
    vec2 v_texcoord;
    vec3 v_lightTS;
    vec3 v_eyeTS;
};

uniform float u_bumpiness;
uniform sampler2D s_diffuse;
uniform sampler2D s_normal;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 70 0
vec4 ps_main(v_varyings IN)
{
#line 72 0
    vec3 n = texture(s_normal, IN.v_texcoord).xyz * vec3(2) - vec3(1);
#line 73 0
    n = fx_normalize(vec3(n.xy * vec2(u_bumpiness), n.z));
#line 74 0
    vec3 l = fx_normalize(IN.v_lightTS);
#line 75 0
    vec3 h = fx_normalize(l + fx_normalize(IN.v_eyeTS));
#line 77 0
    vec3 albedo = texture(s_diffuse, IN.v_texcoord).rgb;
#line 78 0
    float diffuse = fx_saturate(dot(n, l));
#line 79 0
    float specular = fx_pow(fx_saturate(dot(n, h)), 24.0) * 0.4;
#line 80 0
    return vec4(albedo * vec3(0.15 + diffuse) + vec3(specular), 1);
}

void main()
{
    v_varyings fx_arg0;
    fx_arg0.position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.v_texcoord = v_TEXCOORD0;
    fx_arg0.v_lightTS = v_TEXCOORD1;
    fx_arg0.v_eyeTS = v_TEXCOORD2;
    vec4 fx_result = ps_main(fx_arg0);
    o_COLOR0 = fx_result;
}
