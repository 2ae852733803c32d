#version 330 core

uniform mat4 WorldViewProjection;
uniform mat4 World;
uniform mat4x3 WorldRows3;
uniform mat3x4 Basis;
uniform mat2 Rotation2D;
uniform mat3 NormalMatrix;
uniform mat2x3 Affine;
uniform vec4 RowVector;
uniform vec4 ColumnVector;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec2 v_TEXCOORD1;

#line 13 0
vec4 MatrixVS(vec4 position, vec3 normal, out vec3 outNormal, out vec2 outUV)
{
#line 16 0
    vec3 world = WorldRows3 * position;
#line 17 0
    outNormal = mat3(NormalMatrix) * normal + position * Basis * vec3(0.0);
#line 18 0
    outUV = Rotation2D * position.xy + vec3(position.xy, 1.0) * Affine;
#line 19 0
    float extra = dot(RowVector, ColumnVector);
#line 20 0
    return WorldViewProjection * vec4(world, 1.0) + World * position * vec4(extra);
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec3 fx_arg2;
    vec2 fx_arg3;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    vec4 fx_result = MatrixVS(fx_arg0, fx_arg1, fx_arg2, fx_arg3);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_arg2;
    v_TEXCOORD1 = fx_arg3;
}
