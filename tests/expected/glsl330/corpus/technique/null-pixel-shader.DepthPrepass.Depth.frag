#version 330 core

layout(location = 0) out vec4 o_COLOR0;

void main()
{
    o_COLOR0 = vec4(1.0);
}
