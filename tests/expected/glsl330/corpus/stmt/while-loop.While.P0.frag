#version 330 core

uniform float Target;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 WhilePS(vec2 texCoord)
{
#line 12 0
    float low = 0.0;
#line 13 0
    float high = 1.0;
#line 14 0
    int steps = 0;
#line 15 0
    while (steps < 8 && high - low > 0.01)
    {
#line 17 0
        float middle = (low + high) * 0.5;
#line 18 0
        if (middle * middle < Target * texCoord.x)
        {
#line 19 0
            low = middle;
        }
        else
        {
#line 21 0
            high = middle;
        }
#line 22 0
        steps++;
    }
#line 24 0
    return vec4(low, high, float(steps) / 8.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = WhilePS(fx_arg0);
    o_COLOR0 = fx_result;
}
