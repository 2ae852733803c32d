#version 330 core

struct VSOutput
{
    vec4 Position;
    vec3 Normal;
    vec3 Tangent;
    vec3 WorldPosition;
};

uniform mat4 WorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec3 a_TANGENT0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 14 0
VSOutput GeoVS(vec4 position, vec3 normal, vec3 tangent)
{
#line 16 0
    VSOutput output_;
#line 17 0
    output_.Position = WorldViewProjection * position;
#line 18 0
    output_.Normal = normal;
#line 19 0
    output_.Tangent = tangent;
#line 20 0
    output_.WorldPosition = position.xyz;
#line 21 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec3 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TANGENT0;
    VSOutput fx_result = GeoVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.Tangent;
    v_TEXCOORD2 = fx_result.WorldPosition;
}
