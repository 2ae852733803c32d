#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 7 0
vec4 Max3PS(vec2 texCoord)
{
#line 9 0
    float m = max(texCoord.x, max(min(texCoord.y, 0.5), dot(texCoord, vec2(0.5, 0.5))));
#line 10 0
    return vec4(1.0, 1.0, 1.0, 1.0) * vec4(m);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = Max3PS(fx_arg0);
    o_COLOR0 = fx_result;
}
