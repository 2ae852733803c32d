#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 OrderPS()
{
    return vec4(1.0, 1.0, 1.0, 0.5);
}

void main()
{
    vec4 fx_result = OrderPS();
    o_COLOR0 = fx_result;
}
