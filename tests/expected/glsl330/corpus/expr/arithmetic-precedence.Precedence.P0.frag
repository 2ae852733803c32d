#version 330 core

float fx_fmod(float a, float b) { return a - b * trunc(a / b); }
vec2 fx_fmod(vec2 a, vec2 b) { return a - b * trunc(a / b); }
vec3 fx_fmod(vec3 a, vec3 b) { return a - b * trunc(a / b); }
vec4 fx_fmod(vec4 a, vec4 b) { return a - b * trunc(a / b); }

uniform float A;
uniform float B;
uniform float C;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 12 0
vec4 PrecedencePS(vec2 texCoord)
{
#line 14 0
    float x = A + B * C - A / B;
#line 15 0
    float y = A - B - C;
#line 16 0
    float z = A / B / C;
#line 17 0
    float w = fx_fmod(texCoord.x * C, A) + fx_fmod(texCoord.y * A, B);
#line 18 0
    float v = -A * -B + +C;
#line 19 0
    float u = (A + B) * (C - A) / (B + C);
#line 20 0
    return vec4(x, y, z, w + v + u) * vec4(0.01);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = PrecedencePS(fx_arg0);
    o_COLOR0 = fx_result;
}
