#version 330 core

struct VertexIn
{
    vec3 aPos;
    vec3 aNormal;
};
struct VertexOut
{
    vec4 Position;
    vec3 FragPos;
    vec3 Normal;
};

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 34 0
VertexOut vert(VertexIn v)
{
#line 36 0
    VertexOut o;
#line 37 0
    vec4 world = model * vec4(v.aPos, 1.0);
#line 38 0
    o.FragPos = world.xyz;
#line 41 0
    o.Normal = mat3(model) * v.aNormal;
#line 42 0
    o.Position = projection * (view * world);
#line 43 0
    return o;
}

void main()
{
    VertexIn fx_arg0;
    fx_arg0.aPos = a_POSITION0;
    fx_arg0.aNormal = a_NORMAL0;
    VertexOut fx_result = vert(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.FragPos;
    v_TEXCOORD1 = fx_result.Normal;
}
