#version 330 core

uniform vec4 Base;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 13 0
vec4 SwizzlePS(vec2 texCoord)
{
#line 15 0
    vec4 color = Base.wzyx;
#line 16 0
    color.rg = texCoord.yx;
#line 17 0
    color.b = Base.a;
#line 18 0
    vec3 grey = color.ggg;
#line 19 0
    float level = texCoord.x;
#line 20 0
    vec4 splat = vec4(level);
#line 21 0
    vec2 one = vec2(level);
#line 22 0
    color.ar = grey.rb + one;
#line 23 0
    return color.rgba * vec4(0.5) + splat.bgra * vec4(0.25) + Base.xxyy * vec4(0.25);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = SwizzlePS(fx_arg0);
    o_COLOR0 = fx_result;
}
