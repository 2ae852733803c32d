#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 4 0
vec4 AnglePS(vec2 texCoord)
{
#line 6 0
    return vec4(texCoord.yx, 0.5, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = AnglePS(fx_arg0);
    o_COLOR0 = fx_result;
}
