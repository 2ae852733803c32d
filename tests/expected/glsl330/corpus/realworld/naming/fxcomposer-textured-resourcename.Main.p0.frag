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
    vec2 UV;
    vec3 WorldNormal;
    vec3 WorldView;
};

uniform vec3 Lamp0Dir;
uniform float Wrap;
uniform sampler2D ColorSampler;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 82 0
vec4 std_PS(vertexOutput IN)
{
#line 84 0
    vec3 Nn = fx_normalize(IN.WorldNormal);
#line 85 0
    vec3 Ln = -fx_normalize(Lamp0Dir);
#line 86 0
    float wrapped = fx_saturate((dot(Nn, Ln) + Wrap) / (1.0 + Wrap));
#line 87 0
    float rim = fx_pow(1.0 - fx_saturate(dot(Nn, fx_normalize(IN.WorldView))), 3.0) * 0.25;
#line 88 0
    vec3 texel = texture(ColorSampler, IN.UV).rgb;
#line 89 0
    return vec4(texel * vec3(wrapped) + vec3(rim), 1);
}

void main()
{
    vertexOutput fx_arg0;
    fx_arg0.HPosition = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.UV = v_TEXCOORD0;
    fx_arg0.WorldNormal = v_TEXCOORD1;
    fx_arg0.WorldView = v_TEXCOORD2;
    vec4 fx_result = std_PS(fx_arg0);
    o_COLOR0 = fx_result;
}
