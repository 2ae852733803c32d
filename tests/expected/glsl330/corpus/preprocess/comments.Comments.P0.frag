#version 330 core

uniform vec4 Color;

layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 CommentPS()
{
#line 14 0
    return Color;
}

void main()
{
    vec4 fx_result = CommentPS();
    o_COLOR0 = fx_result;
}
