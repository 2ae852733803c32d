#version 330 core

struct VSOutput
{
    vec4 Position;
    vec3 Normal;
    vec3 ToEye;
};

uniform mat4 World;
uniform mat4 ViewProjection;
uniform vec3 EyePosition;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 25 0
VSOutput EnvVS(vec4 position, vec3 normal)
{
#line 27 0
    VSOutput output_;
#line 28 0
    vec4 world = World * position;
#line 29 0
    output_.Position = ViewProjection * world;
#line 30 0
    output_.Normal = mat3(World) * normal;
#line 31 0
    output_.ToEye = EyePosition - world.xyz;
#line 32 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    VSOutput fx_result = EnvVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.ToEye;
}
