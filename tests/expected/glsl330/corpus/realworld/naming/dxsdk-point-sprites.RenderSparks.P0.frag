#version 330 core

uniform sampler2D g_samSpark;

in vec4 v_COLOR0;
uniform bool fx_point_sprite;
layout(location = 0) out vec4 o_COLOR0;

#line 51 0
vec4 SparkPS(vec4 Color, vec2 Tex)
{
#line 53 0
    return texture(g_samSpark, Tex) * Color;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = v_COLOR0;
    fx_arg1 = (fx_point_sprite ? vec2(gl_PointCoord.x, 1.0 - gl_PointCoord.y) : vec2(0));
    vec4 fx_result = SparkPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
