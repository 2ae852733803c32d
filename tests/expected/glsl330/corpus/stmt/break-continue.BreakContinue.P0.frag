#version 330 core

uniform vec4 Samples[8];

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 BreakPS(vec2 texCoord)
{
#line 12 0
    vec4 sum = vec4(0);
#line 13 0
    int used = 0;
#line 14 0
    for (int i = 0; i < 8; i++)
    {
#line 16 0
        if (Samples[i].w <= 0.0)
        {
#line 17 0
            continue;
        }
#line 18 0
        if (used >= 4)
        {
#line 19 0
            break;
        }
#line 20 0
        for (int j = 0; j < 2; j++)
        {
#line 22 0
            if (j == 1 && texCoord.x > 0.5)
            {
#line 23 0
                break;
            }
#line 24 0
            sum += Samples[i] * vec4(j + 1);
        }
#line 26 0
        used++;
    }
#line 28 0
    return used > 0 ? sum / vec4(used) : vec4(0.0, 0.0, 0.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = BreakPS(fx_arg0);
    o_COLOR0 = fx_result;
}
