#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 3 2
vec4 Brighten(vec4 color)
{
#line 5 2
    return vec4(color.rgb * vec3(1.25), color.a);
}
#line 6 0
vec4 OncePS(vec2 texCoord)
{
#line 8 0
    return Brighten(vec4(texCoord, 0.25, 1.0));
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = OncePS(fx_arg0);
    o_COLOR0 = fx_result;
}
