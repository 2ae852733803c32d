#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct vertexOutput
{
    vec4 HPosition;
    vec2 UV;
    vec3 WorldNormal;
    vec3 WorldTangent;
    vec3 WorldBinormal;
    vec3 WorldView;
};

uniform vec3 Lamp0Dir;
uniform vec3 SurfaceColor;
uniform float Bump;
uniform float Kr;
uniform sampler2D NormalSampler;
uniform samplerCube EnvSampler;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
in vec3 v_TEXCOORD3;
in vec3 v_TEXCOORD4;
layout(location = 0) out vec4 o_COLOR0;

#line 113 0
vec4 bumpReflect_PS(vertexOutput IN)
{
#line 115 0
    vec3 Nn = fx_normalize(IN.WorldNormal);
#line 116 0
    vec3 Tn = fx_normalize(IN.WorldTangent);
#line 117 0
    vec3 Bn = fx_normalize(IN.WorldBinormal);
#line 118 0
    vec3 bump = vec3(Bump) * (texture(NormalSampler, IN.UV).xyz - vec3(0.5));
#line 119 0
    Nn = fx_normalize(Nn + vec3(bump.x) * Tn + vec3(bump.y) * Bn);
#line 121 0
    vec3 Vn = fx_normalize(IN.WorldView);
#line 122 0
    vec3 reflection = texture(EnvSampler, reflect(-Vn, Nn)).rgb;
#line 123 0
    float diffuse = fx_saturate(dot(Nn, -fx_normalize(Lamp0Dir))) * 0.8 + 0.2;
#line 124 0
    return vec4(SurfaceColor * vec3(diffuse) + vec3(Kr) * reflection, 1);
}

void main()
{
    vertexOutput fx_arg0;
    fx_arg0.HPosition = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.UV = v_TEXCOORD0;
    fx_arg0.WorldNormal = v_TEXCOORD1;
    fx_arg0.WorldTangent = v_TEXCOORD2;
    fx_arg0.WorldBinormal = v_TEXCOORD3;
    fx_arg0.WorldView = v_TEXCOORD4;
    vec4 fx_result = bumpReflect_PS(fx_arg0);
    o_COLOR0 = fx_result;
}
