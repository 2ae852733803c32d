#version 330 core

struct VS_INPUT
{
    vec4 Position;
    vec3 Normal;
};
struct VS_OUTPUT
{
    vec4 Position;
    vec3 Normal;
    vec3 ViewDir;
    float Phase;
};

uniform mat4 matWorldViewProjection;
uniform mat4 matWorldInverseTranspose;
uniform mat4 matWorld;
uniform vec4 vViewPosition;
uniform float fTime0_X;
uniform float fAmplitude;
uniform float fFrequency;
uniform float fSpeed;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out float v_TEXCOORD2;

#line 64 0
VS_OUTPUT Effects_Wobble_Pass_0_Vertex_Shader_vs_main(VS_INPUT Input)
{
#line 66 0
    VS_OUTPUT Output;
#line 69 0
    float fPhase = Input.Position.y * fFrequency + fTime0_X * fSpeed;
#line 70 0
    vec4 vMoved = Input.Position + vec4(Input.Normal * vec3(sin(fPhase)) * vec3(fAmplitude), 0.0);
#line 72 0
    Output.Position = matWorldViewProjection * vMoved;
#line 73 0
    Output.Normal = mat3(matWorldInverseTranspose) * Input.Normal;
#line 74 0
    Output.ViewDir = vViewPosition.xyz - (matWorld * vMoved).xyz;
#line 75 0
    Output.Phase = sin(fPhase);
#line 77 0
    return Output;
}

void main()
{
    VS_INPUT fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    VS_OUTPUT fx_result = Effects_Wobble_Pass_0_Vertex_Shader_vs_main(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.ViewDir;
    v_TEXCOORD2 = fx_result.Phase;
}
