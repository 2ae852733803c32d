#version 330 core

float fx_fmod(float a, float b) { return a - b * trunc(a / b); }
vec2 fx_fmod(vec2 a, vec2 b) { return a - b * trunc(a / b); }
vec3 fx_fmod(vec3 a, vec3 b) { return a - b * trunc(a / b); }
vec4 fx_fmod(vec4 a, vec4 b) { return a - b * trunc(a / b); }

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 PatternPS(vec2 texCoord)
{
#line 12 0
    vec2 cell = floor(texCoord * vec2(8.0));
#line 13 0
    float on = fx_fmod(cell.x + cell.y, 2.0);
#line 14 0
    return vec4(on, on, on, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = PatternPS(fx_arg0);
    o_COLOR0 = fx_result;
}
