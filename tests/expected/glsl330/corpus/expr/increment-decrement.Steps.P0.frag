#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 StepPS(vec2 texCoord)
{
#line 11 0
    int i = 0;
#line 12 0
    int j = 10;
#line 13 0
    float total = 0.0;
#line 14 0
    while (i < 4)
    {
#line 16 0
        total += texCoord.x * float(i++);
#line 17 0
        --j;
    }
#line 19 0
    int before = j--;
#line 20 0
    int after = ++i;
#line 21 0
    float f = 0.5;
#line 22 0
    f++;
#line 23 0
    --f;
#line 24 0
    return vec4(total * 0.1, float(before) * 0.1, float(after) * 0.1, f);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = StepPS(fx_arg0);
    o_COLOR0 = fx_result;
}
