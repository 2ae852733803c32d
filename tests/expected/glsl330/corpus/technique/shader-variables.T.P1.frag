#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 4 0
vec4 PS(vec4 c)
{
    return c;
}

void main()
{
    vec4 fx_arg0;
    fx_arg0 = vec4(1.0, 0.0, 0.0, 1.0);
    vec4 fx_result = PS(fx_arg0);
    o_COLOR0 = fx_result;
}
