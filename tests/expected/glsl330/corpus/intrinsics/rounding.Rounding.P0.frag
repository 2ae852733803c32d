#version 330 core

float fx_fmod(float a, float b) { return a - b * trunc(a / b); }
vec2 fx_fmod(vec2 a, vec2 b) { return a - b * trunc(a / b); }
vec3 fx_fmod(vec3 a, vec3 b) { return a - b * trunc(a / b); }
vec4 fx_fmod(vec4 a, vec4 b) { return a - b * trunc(a / b); }

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 RoundPS(vec2 texCoord)
{
#line 11 0
    vec2 x = texCoord * vec2(7.0) - vec2(3.5);
#line 12 0
    vec2 f = fract(x);
#line 13 0
    vec2 m = fx_fmod(x, vec2(1.5));
#line 14 0
    vec2 fl = floor(x);
#line 15 0
    vec2 ce = ceil(x);
#line 16 0
    vec2 ro = roundEven(x);
#line 17 0
    vec2 tr = trunc(x);
#line 18 0
    vec2 ab = abs(x);
#line 19 0
    vec2 sg = sign(x);
#line 20 0
    vec2 whole;
#line 21 0
    vec2 part = modf(x, whole);
#line 22 0
    vec2 sum = f + m + fl + ce + ro + tr + ab + sg + part + whole;
#line 23 0
    return vec4(fract(sum * vec2(0.1)), 0.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = RoundPS(fx_arg0);
    o_COLOR0 = fx_result;
}
