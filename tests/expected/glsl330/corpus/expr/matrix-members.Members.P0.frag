#version 330 core

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 18 0
vec4 MemberPS(vec3 color)
{
#line 20 0
    return vec4(fract(color), 1.0);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = MemberPS(fx_arg0);
    o_COLOR0 = fx_result;
}
