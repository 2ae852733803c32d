#version 330 core

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 14 0
vec4 MajorPS(vec3 normal)
{
#line 16 0
    return vec4(normalize(normal) * vec3(0.5) + vec3(0.5), 1.0);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = MajorPS(fx_arg0);
    o_COLOR0 = fx_result;
}
