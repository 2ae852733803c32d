#version 330 core

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 34 0
vec4 MulPS(vec3 normal, vec3 extra)
{
#line 36 0
    return vec4(normalize(normal) * vec3(0.5) + vec3(0.5), fract(extra.x));
}

void main()
{
    vec3 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = MulPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
