#version 330 core

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord;
};

uniform mat4 WorldViewProjection;
uniform float Displacement;
uniform sampler2D fx_HeightMap_PointClamp;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;

#line 24 0
VSOutput MethodsVS(vec4 position, vec3 normal, vec2 texCoord)
{
#line 26 0
    VSOutput output_;
#line 27 0
    float height = textureLod(fx_HeightMap_PointClamp, texCoord, 0.0).r;
#line 28 0
    vec4 displaced = vec4(position.xyz + normal * vec3(height) * vec3(Displacement), 1.0);
#line 29 0
    output_.Position = WorldViewProjection * displaced;
#line 30 0
    output_.TexCoord = texCoord;
#line 31 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    VSOutput fx_result = MethodsVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TexCoord;
}
