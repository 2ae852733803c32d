#version 330 core

float fx_pow(float x, float y) { return isnan(x) || isnan(y) || x < 0.0 ? uintBitsToFloat(0x7fc00000u) : y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : uintBitsToFloat(0x7f800000u)) : pow(x, y); }
vec2 fx_pow(vec2 x, vec2 y) { return vec2(fx_pow(x.x, y.x), fx_pow(x.y, y.y)); }
vec3 fx_pow(vec3 x, vec3 y) { return vec3(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z)); }
vec4 fx_pow(vec4 x, vec4 y) { return vec4(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z), fx_pow(x.w, y.w)); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform vec3 gLightVecW;
uniform vec4 gAmbientMtrl;
uniform vec4 gAmbientLight;
uniform vec4 gDiffuseMtrl;
uniform vec4 gDiffuseLight;
uniform vec4 gSpecularMtrl;
uniform vec4 gSpecularLight;
uniform float gSpecularPower;
uniform sampler2D TexS;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec2 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 60 0
vec4 PhongPS(vec3 normalW, vec3 toEyeW, vec2 tex0)
{
#line 62 0
    vec3 n = fx_normalize(normalW);
#line 63 0
    vec3 v = fx_normalize(toEyeW);
#line 66 0
    vec3 l = -fx_normalize(gLightVecW);
#line 68 0
    float lambert = max(dot(l, n), 0.0);
#line 69 0
    float phong = fx_pow(max(dot(reflect(-l, n), v), 0.0), gSpecularPower);
#line 71 0
    vec4 texColor = texture(TexS, tex0);
#line 72 0
    vec3 lit = (gAmbientMtrl * gAmbientLight).rgb + vec3(lambert) * (gDiffuseMtrl * gDiffuseLight).rgb;
#line 73 0
    vec3 color = lit * texColor.rgb + vec3(phong) * (gSpecularMtrl * gSpecularLight).rgb;
#line 75 0
    return vec4(color, gDiffuseMtrl.a * texColor.a);
}

void main()
{
    vec3 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    fx_arg2 = v_TEXCOORD2;
    vec4 fx_result = PhongPS(fx_arg0, fx_arg1, fx_arg2);
    o_COLOR0 = fx_result;
}
