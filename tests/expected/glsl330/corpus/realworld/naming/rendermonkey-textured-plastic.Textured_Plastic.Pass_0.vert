#version 330 core

struct VS_INPUT
{
    vec4 Position;
    vec3 Normal;
    vec2 Texcoord;
};
struct VS_OUTPUT
{
    vec4 Position;
    vec2 Texcoord;
    vec3 Normal;
    vec3 LightDir;
    vec3 ViewDir;
};

uniform mat4 matViewProjection;
uniform vec4 vViewPosition;
uniform vec4 vLightPosition;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;
out vec3 v_TEXCOORD3;

#line 40 0
VS_OUTPUT Textured_Plastic_Pass_0_Vertex_Shader_vs_main(VS_INPUT Input)
{
#line 42 0
    VS_OUTPUT Output;
#line 44 0
    Output.Position = matViewProjection * Input.Position;
#line 45 0
    Output.Texcoord = Input.Texcoord;
#line 46 0
    Output.Normal = Input.Normal;
#line 47 0
    Output.LightDir = vLightPosition.xyz - Input.Position.xyz;
#line 48 0
    Output.ViewDir = vViewPosition.xyz - Input.Position.xyz;
#line 50 0
    return Output;
}

void main()
{
    VS_INPUT fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    fx_arg0.Texcoord = a_TEXCOORD0;
    VS_OUTPUT fx_result = Textured_Plastic_Pass_0_Vertex_Shader_vs_main(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Texcoord;
    v_TEXCOORD1 = fx_result.Normal;
    v_TEXCOORD2 = fx_result.LightDir;
    v_TEXCOORD3 = fx_result.ViewDir;
}
