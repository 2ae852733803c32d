#version 330 core

in vec3 v_TEXCOORD0;
in float v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 15 0
vec4 MatrixFnPS(vec3 normal, float det)
{
#line 17 0
    vec3 n = normalize(normal) * vec3(sign(det));
#line 18 0
    return vec4(n * vec3(0.5) + vec3(0.5), 1.0);
}

void main()
{
    vec3 fx_arg0;
    float fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = MatrixFnPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
