#version 330 core

uniform float Scale;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 ScopePS(vec2 texCoord)
{
#line 12 0
    float value = texCoord.x;
    {
#line 14 0
        float value = texCoord.y * Scale;
        {
#line 16 0
            float Scale = 0.5;
#line 17 0
            value *= Scale;
        }
#line 19 0
        texCoord.x += value;
    }
#line 21 0
    for (int i = 0; i < 2; i++)
    {
#line 23 0
        float value = float(i) * 0.25;
#line 24 0
        texCoord.y += value;
    }
#line 26 0
    return vec4(value, texCoord, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ScopePS(fx_arg0);
    o_COLOR0 = fx_result;
}
