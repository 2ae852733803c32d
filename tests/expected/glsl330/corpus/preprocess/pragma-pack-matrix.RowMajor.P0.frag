#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 PackedPS()
{
#line 13 0
    return vec4(1.0, 1.0, 1.0, 1.0);
}

void main()
{
    vec4 fx_result = PackedPS();
    o_COLOR0 = fx_result;
}
