#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VertexShaderInput
{
    vec4 Position;
    vec2 TexCoord;
    vec3 Normal;
    vec3 Binormal;
    vec3 Tangent;
};
struct VertexShaderOutput
{
    vec4 Position;
    vec2 TexCoord;
    vec3 View;
    mat3 WorldToTangentSpace;
};

uniform mat4 World;
uniform mat4 View;
uniform mat4 Projection;
uniform vec3 EyePosition;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 2) in vec3 a_NORMAL0;
layout(location = 3) in vec3 a_BINORMAL0;
layout(location = 4) in vec3 a_TANGENT0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out mat3 v_TEXCOORD2;

#line 54 0
VertexShaderOutput VertexShaderFunction(VertexShaderInput input_, vec3 Normal)
{
#line 56 0
    VertexShaderOutput output_;
#line 58 0
    vec4 worldPosition = World * input_.Position;
#line 59 0
    vec4 viewPosition = View * worldPosition;
#line 60 0
    output_.Position = Projection * viewPosition;
#line 61 0
    output_.TexCoord = input_.TexCoord;
#line 63 0
    output_.WorldToTangentSpace[0] = (mat3x4(World) * fx_normalize(input_.Tangent)).xyz;
#line 64 0
    output_.WorldToTangentSpace[1] = (mat3x4(World) * fx_normalize(input_.Binormal)).xyz;
#line 65 0
    output_.WorldToTangentSpace[2] = (mat3x4(World) * fx_normalize(input_.Normal)).xyz;
#line 67 0
    output_.View = fx_normalize(vec4(EyePosition, 1.0) - worldPosition).xyz;
#line 69 0
    return output_;
}

void main()
{
    VertexShaderInput fx_arg0;
    vec3 fx_arg1;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.TexCoord = a_TEXCOORD0;
    fx_arg0.Normal = a_NORMAL0;
    fx_arg0.Binormal = a_BINORMAL0;
    fx_arg0.Tangent = a_TANGENT0;
    fx_arg1 = a_NORMAL0;
    VertexShaderOutput fx_result = VertexShaderFunction(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TexCoord;
    v_TEXCOORD1 = fx_result.View;
    v_TEXCOORD2 = fx_result.WorldToTangentSpace;
}
