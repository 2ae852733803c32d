#version 330 core

float fx_pow(float x, float y) { return isnan(x) || isnan(y) || x < 0.0 ? uintBitsToFloat(0x7fc00000u) : y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : uintBitsToFloat(0x7f800000u)) : pow(x, y); }
vec2 fx_pow(vec2 x, vec2 y) { return vec2(fx_pow(x.x, y.x), fx_pow(x.y, y.y)); }
vec3 fx_pow(vec3 x, vec3 y) { return vec3(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z)); }
vec4 fx_pow(vec4 x, vec4 y) { return vec4(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z), fx_pow(x.w, y.w)); }

uniform float Exposure;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 ExpPS(vec2 texCoord)
{
#line 12 0
    float x = texCoord.x + 0.01;
#line 13 0
    float a = exp(-x * Exposure);
#line 14 0
    float b = exp2(x) * 0.5;
#line 15 0
    float c = log(1.0 + x) + log2(1.0 + x) + (log2(1.0 + x) * 0.30102999566398120);
#line 16 0
    float d = fx_pow(x, 2.2);
#line 17 0
    float e = sqrt(x) * inversesqrt(x + 1.0);
#line 18 0
    return vec4(a, b * c, d + e, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ExpPS(fx_arg0);
    o_COLOR0 = fx_result;
}
