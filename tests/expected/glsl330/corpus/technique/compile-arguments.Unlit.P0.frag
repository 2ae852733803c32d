#version 330 core

in vec4 v_COLOR0;
layout(location = 0) out vec4 o_COLOR0;

#line 20 0
vec4 TonePS(vec4 color, int levels, float gain)
{
#line 22 0
    return vec4(floor(color.rgb * vec3(levels)) / vec3(levels) * vec3(gain), color.a);
}

void main()
{
    vec4 fx_arg0;
    int fx_arg1;
    float fx_arg2;
    fx_arg1 = 256;
    fx_arg2 = 1.0;
    fx_arg0 = v_COLOR0;
    vec4 fx_result = TonePS(fx_arg0, fx_arg1, fx_arg2);
    o_COLOR0 = fx_result;
}
