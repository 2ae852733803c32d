#version 330 core

uniform int Mode;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 IfPS(vec2 texCoord)
{
#line 12 0
    vec4 color = vec4(0.0, 0.0, 0.0, 1.0);
#line 13 0
    if (Mode == 0)
    {
#line 15 0
        color.r = 1.0;
    }
    else
    {
#line 17 0
        if (Mode == 1)
        {
#line 19 0
            color.g = texCoord.x;
        }
        else
        {
#line 23 0
            color.b = texCoord.y;
        }
    }
#line 26 0
    if (texCoord.x > 0.5)
    {
#line 27 0
        if (texCoord.y > 0.5)
        {
#line 28 0
            color.rgb *= vec3(0.5);
        }
        else
        {
#line 30 0
            color.rgb *= vec3(0.75);
        }
    }
#line 32 0
    if (color.g > 0.9)
    {
        color.a = 0.5;
    }
#line 33 0
    return color;
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = IfPS(fx_arg0);
    o_COLOR0 = fx_result;
}
