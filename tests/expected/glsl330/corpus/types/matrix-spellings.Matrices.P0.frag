#version 330 core

in vec3 v_TEXCOORD0;
in vec2 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 23 0
vec4 MatrixPS(vec3 normal, vec2 uv)
{
#line 25 0
    return vec4(normalize(normal) * vec3(0.5) + vec3(0.5), fract(uv.x));
}

void main()
{
    vec3 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = MatrixPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
