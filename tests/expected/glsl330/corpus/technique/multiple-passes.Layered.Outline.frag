#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 19 0
vec4 OutlinePS()
{
    return vec4(0.0, 0.0, 0.0, 1.0);
}

void main()
{
    vec4 fx_result = OutlinePS();
    o_COLOR0 = fx_result;
}
