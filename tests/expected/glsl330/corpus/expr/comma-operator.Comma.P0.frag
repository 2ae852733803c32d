#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 CommaPS(vec2 texCoord)
{
#line 11 0
    float a = 0.0;
#line 12 0
    float b = 1.0;
#line 13 0
    int i;
#line 14 0
    int j;
#line 15 0
    for (i = 0, j = 3; i < j; i++, j--)
    {
#line 17 0
        a += texCoord.x;
#line 18 0
        b -= 0.1;
    }
#line 20 0
    float c = (a *= 0.5, b + a);
#line 21 0
    return vec4(a, b, c, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = CommaPS(fx_arg0);
    o_COLOR0 = fx_result;
}
