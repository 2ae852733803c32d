#version 330 core

struct LampVertexToPixel
{
    vec4 Position;
    vec2 TexCoords;
    vec3 Normal;
    vec3 WorldPos;
};

uniform mat4 xWorldViewProjection;
uniform mat4 xWorld;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 37 0
LampVertexToPixel LampVS(vec4 inPos, vec3 inNormal, vec2 inTexCoords)
{
#line 39 0
    LampVertexToPixel Output = LampVertexToPixel(vec4(float(0.0)), vec2(float(0.0)), vec3(float(0.0)), vec3(float(0.0)));
#line 41 0
    Output.Position = xWorldViewProjection * inPos;
#line 42 0
    Output.WorldPos = (xWorld * inPos).xyz;
#line 43 0
    Output.Normal = mat3(xWorld) * inNormal;
#line 44 0
    Output.TexCoords = inTexCoords;
#line 46 0
    return Output;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    LampVertexToPixel fx_result = LampVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TexCoords;
    v_TEXCOORD1 = fx_result.Normal;
    v_TEXCOORD2 = fx_result.WorldPos;
}
