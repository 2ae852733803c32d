#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VertexShaderInput
{
    vec4 Position;
    vec4 Normal;
    vec2 TextureCoordinate;
};
struct VertexShaderOutput
{
    vec4 Position;
    vec3 Normal;
    vec2 TextureCoordinate;
};

uniform mat4 World;
uniform mat4 View;
uniform mat4 Projection;
uniform mat4 WorldInverseTranspose;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec3 v_TEXCOORD0;
out vec2 v_TEXCOORD1;

#line 52 0
VertexShaderOutput MainVS(VertexShaderInput input_)
{
#line 54 0
    VertexShaderOutput output_;
#line 56 0
    vec4 worldPosition = World * input_.Position;
#line 57 0
    vec4 viewPosition = View * worldPosition;
#line 58 0
    output_.Position = Projection * viewPosition;
#line 60 0
    output_.Normal = fx_normalize((WorldInverseTranspose * input_.Normal).xyz);
#line 61 0
    output_.TextureCoordinate = input_.TextureCoordinate;
#line 62 0
    return output_;
}

void main()
{
    VertexShaderInput fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    fx_arg0.TextureCoordinate = a_TEXCOORD0;
    VertexShaderOutput fx_result = MainVS(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.TextureCoordinate;
}
