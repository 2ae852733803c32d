#version 330 core

uniform vec4 Kernel[5];
uniform int Count;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 AttrPS(vec2 texCoord)
{
#line 13 0
    vec4 sum = vec4(0);
#line 14 0
    for (int i = 0; i < 5; i++)
    {
#line 17 0
        sum += Kernel[i] * vec4(texCoord.x);
    }
#line 19 0
    for (int j = 0; j < 4; j++)
    {
#line 22 0
        sum.x += float(j) * 0.01;
    }
#line 24 0
    int k = 0;
#line 25 0
    while (k < Count)
    {
#line 28 0
        sum.y += 0.01;
#line 29 0
        k++;
    }
#line 31 0
    do
    {
#line 34 0
        sum.z *= 0.5;
#line 35 0
        k--;
    }
    while (k > 0);
#line 37 0
    return sum;
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = AttrPS(fx_arg0);
    o_COLOR0 = fx_result;
}
