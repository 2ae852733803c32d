#version 330 core

uniform mat4 WorldViewProjection;
uniform mat4 World;
uniform vec3 CameraPosition;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec4 a_COLOR0;
out vec4 v_COLOR0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 7 0
void SemanticVS(vec4 position, vec3 normal, vec4 color, out vec4 outPosition, out vec4 outColor, out vec3 outNormal, out vec3 outView)
{
#line 15 0
    outPosition = WorldViewProjection * position;
#line 16 0
    outColor = color;
#line 17 0
    outNormal = mat3(World) * normal;
#line 18 0
    outView = CameraPosition - (World * position).xyz;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec4 fx_arg2;
    vec4 fx_arg3;
    vec4 fx_arg4;
    vec3 fx_arg5;
    vec3 fx_arg6;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_COLOR0;
    SemanticVS(fx_arg0, fx_arg1, fx_arg2, fx_arg3, fx_arg4, fx_arg5, fx_arg6);
    vec4 fx_position = fx_arg3;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_arg4;
    v_TEXCOORD0 = fx_arg5;
    v_TEXCOORD1 = fx_arg6;
}
