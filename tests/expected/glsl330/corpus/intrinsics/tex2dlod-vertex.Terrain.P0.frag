#version 330 core

in float v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 31 0
vec4 HeightPS(float height)
{
#line 33 0
    return mix(vec4(0.1, 0.3, 0.1, 1.0), vec4(0.9, 0.9, 0.9, 1.0), vec4(height));
}

void main()
{
    float fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = HeightPS(fx_arg0);
    o_COLOR0 = fx_result;
}
