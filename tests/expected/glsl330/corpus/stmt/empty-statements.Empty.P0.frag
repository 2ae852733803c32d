#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 EmptyPS(vec2 texCoord)
{
#line 12 0
    vec4 color = vec4(texCoord, 1.0, 1.0);
    {
    }
#line 14 0
    if (color.r > 2.0)
    {
    }
    else
    {
    }
#line 15 0
    for (int i = 0; i < 1; i++)
    {
    }
#line 16 0
    return color;
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = EmptyPS(fx_arg0);
    o_COLOR0 = fx_result;
}
