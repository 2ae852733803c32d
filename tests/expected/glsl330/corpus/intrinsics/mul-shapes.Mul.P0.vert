#version 330 core

struct VSOutput
{
    vec4 Position;
    vec3 Normal;
    vec3 Extra;
};

uniform mat4 World;
uniform mat4 ViewProjection;
uniform mat3 NormalMatrix;
uniform mat4x3 WorldAffine;
uniform float Scale;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 16 0
VSOutput MulVS(vec4 position, vec3 normal)
{
#line 18 0
    VSOutput output_;
#line 19 0
    mat4 worldViewProjection = ViewProjection * World;
#line 20 0
    output_.Position = worldViewProjection * position;
#line 21 0
    vec3 n1 = NormalMatrix * normal;
#line 22 0
    vec3 n2 = normal * NormalMatrix;
#line 23 0
    mat3 twice = NormalMatrix * NormalMatrix;
#line 24 0
    output_.Normal = twice * (n1 + n2);
#line 25 0
    vec3 affine = WorldAffine * position;
#line 26 0
    vec3 truncated = (mat3x4(World) * normal).xyz;
#line 27 0
    vec4 columns = position * World;
#line 28 0
    float d = dot(normal, normal);
#line 29 0
    vec3 scaled = Scale * normal;
#line 30 0
    output_.Extra = affine + truncated + columns.xyz + vec3(d) + scaled;
#line 31 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    VSOutput fx_result = MulVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.Extra;
}
