#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 ProfilePS(vec2 texCoord)
{
#line 11 0
    return vec4(texCoord, 0.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ProfilePS(fx_arg0);
    o_COLOR0 = fx_result;
}
