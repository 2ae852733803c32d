#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VS_INPUT
{
    vec4 Position;
    vec3 Normal;
    vec2 TexCoord;
    ivec4 BoneIndices;
    vec4 BoneWeights;
};
struct VS_OUTPUT
{
    vec4 Position;
    vec3 Normal;
    vec2 TexCoord;
    vec3 ToCamera;
};

uniform mat4 Bones[59];
uniform mat4 View;
uniform mat4 Projection;
uniform vec3 CameraPosition;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
layout(location = 3) in vec4 a_BLENDINDICES0;
layout(location = 4) in vec4 a_BLENDWEIGHT0;
out vec3 v_TEXCOORD0;
out vec2 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 53 0
VS_OUTPUT VertexShaderFunction(VS_INPUT input_)
{
#line 55 0
    VS_OUTPUT output_;
#line 58 0
    mat4 skinTransform = mat4(vec4(0), vec4(0), vec4(0), vec4(0));
#line 59 0
    skinTransform += matrixCompMult(Bones[input_.BoneIndices.x], mat4(vec4(input_.BoneWeights.x), vec4(input_.BoneWeights.x), vec4(input_.BoneWeights.x), vec4(input_.BoneWeights.x)));
#line 60 0
    skinTransform += matrixCompMult(Bones[input_.BoneIndices.y], mat4(vec4(input_.BoneWeights.y), vec4(input_.BoneWeights.y), vec4(input_.BoneWeights.y), vec4(input_.BoneWeights.y)));
#line 61 0
    skinTransform += matrixCompMult(Bones[input_.BoneIndices.z], mat4(vec4(input_.BoneWeights.z), vec4(input_.BoneWeights.z), vec4(input_.BoneWeights.z), vec4(input_.BoneWeights.z)));
#line 62 0
    skinTransform += matrixCompMult(Bones[input_.BoneIndices.w], mat4(vec4(input_.BoneWeights.w), vec4(input_.BoneWeights.w), vec4(input_.BoneWeights.w), vec4(input_.BoneWeights.w)));
#line 64 0
    vec4 position = skinTransform * input_.Position;
#line 65 0
    output_.Position = Projection * (View * position);
#line 66 0
    output_.Normal = fx_normalize(mat3(skinTransform) * input_.Normal);
#line 67 0
    output_.TexCoord = input_.TexCoord;
#line 68 0
    output_.ToCamera = CameraPosition - position.xyz;
#line 70 0
    return output_;
}

void main()
{
    VS_INPUT fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    fx_arg0.TexCoord = a_TEXCOORD0;
    fx_arg0.BoneIndices = ivec4(a_BLENDINDICES0);
    fx_arg0.BoneWeights = a_BLENDWEIGHT0;
    VS_OUTPUT fx_result = VertexShaderFunction(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.TexCoord;
    v_TEXCOORD2 = fx_result.ToCamera;
}
