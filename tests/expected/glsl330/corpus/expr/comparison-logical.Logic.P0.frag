#version 330 core

uniform float Threshold;
uniform bool Enabled;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 LogicPS(vec2 texCoord)
{
#line 13 0
    bool lower = texCoord.x < Threshold && texCoord.y <= Threshold;
#line 14 0
    bool upper = texCoord.x > Threshold || texCoord.y >= Threshold;
#line 15 0
    bool same = texCoord.x == texCoord.y;
#line 16 0
    bool differ = texCoord.x != texCoord.y;
#line 17 0
    bool pick = !Enabled || lower && !upper;
#line 18 0
    float r = pick ? 1.0 : 0.0;
#line 19 0
    float g = (same || differ) && Enabled ? 0.5 : 0.0;
#line 20 0
    return vec4(r, g, float(lower), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = LogicPS(fx_arg0);
    o_COLOR0 = fx_result;
}
