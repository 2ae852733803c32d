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
};

uniform vec3 Lamp0Dir;
uniform vec3 StripeColor;
uniform vec3 BaseColor;
uniform sampler2D StripeSampler;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 98 0
vec4 stripes_PS(vertexOutput IN)
{
#line 100 0
    float stripe = texture(StripeSampler, IN.UV).x;
#line 101 0
    vec3 albedo = mix(StripeColor, BaseColor, vec3(stripe));
#line 102 0
    float diffuse = fx_saturate(dot(fx_normalize(IN.WorldNormal), -fx_normalize(Lamp0Dir))) * 0.75 + 0.25;
#line 103 0
    return vec4(albedo * vec3(diffuse), 1);
}

void main()
{
    vertexOutput fx_arg0;
    fx_arg0.HPosition = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.UV = v_TEXCOORD0;
    fx_arg0.WorldNormal = v_TEXCOORD1;
    vec4 fx_result = stripes_PS(fx_arg0);
    o_COLOR0 = fx_result;
}
