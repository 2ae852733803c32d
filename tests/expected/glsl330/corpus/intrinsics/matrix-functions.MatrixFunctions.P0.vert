#version 330 core

uniform mat4 World;
uniform mat4 ViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out float v_TEXCOORD1;

#line 5 0
vec4 MatrixFnVS(vec4 position, vec3 normal, out vec3 outNormal, out float outDet)
{
#line 8 0
    mat3 rotation = mat3(World);
#line 9 0
    mat3 inverseTranspose = transpose(transpose(rotation));
#line 10 0
    outNormal = inverseTranspose * normal;
#line 11 0
    outDet = determinant(rotation);
#line 12 0
    return ViewProjection * (World * position);
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec3 fx_arg2;
    float fx_arg3;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    vec4 fx_result = MatrixFnVS(fx_arg0, fx_arg1, fx_arg2, fx_arg3);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_arg2;
    v_TEXCOORD1 = fx_arg3;
}
