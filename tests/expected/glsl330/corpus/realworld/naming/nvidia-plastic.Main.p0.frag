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

struct vertexOutput
{
    vec4 HPosition;
    vec3 LightVec;
    vec3 WorldNormal;
    vec3 WorldView;
};

uniform vec3 Lamp0Color;
uniform vec3 AmbiColor;
uniform vec3 SurfaceColor;
uniform float Ks;
uniform float SpecExpon;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 97 0
vec4 plastic_PS(vertexOutput IN)
{
#line 99 0
    vec3 Nn = fx_normalize(IN.WorldNormal);
#line 100 0
    vec3 Ln = fx_normalize(IN.LightVec);
#line 101 0
    vec3 Vn = fx_normalize(IN.WorldView);
#line 102 0
    vec3 Hn = fx_normalize(Vn + Ln);
#line 103 0
    vec4 litV = fx_lit(dot(Ln, Nn), dot(Hn, Nn), SpecExpon);
#line 104 0
    vec3 diffuse = SurfaceColor * (vec3(litV.y) * Lamp0Color + AmbiColor);
#line 105 0
    vec3 specular = vec3(Ks * litV.z) * Lamp0Color;
#line 106 0
    return vec4(diffuse + specular, 1);
}

void main()
{
    vertexOutput fx_arg0;
    fx_arg0.HPosition = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.LightVec = v_TEXCOORD0;
    fx_arg0.WorldNormal = v_TEXCOORD1;
    fx_arg0.WorldView = v_TEXCOORD2;
    vec4 fx_result = plastic_PS(fx_arg0);
    o_COLOR0 = fx_result;
}
