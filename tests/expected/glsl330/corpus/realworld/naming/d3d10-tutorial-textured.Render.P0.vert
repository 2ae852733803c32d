#version 330 core

struct VS_INPUT
{
    vec4 Pos;
    vec3 Norm;
    vec2 Tex;
};
struct PS_INPUT
{
    vec4 Pos;
    vec3 Norm;
    vec2 Tex;
};

uniform mat4 mWorldViewProjection;
uniform mat4 mWorld;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec3 v_TEXCOORD0;
out vec2 v_TEXCOORD1;

#line 58 0
PS_INPUT VS(VS_INPUT input_)
{
#line 60 0
    PS_INPUT output_ = PS_INPUT(vec4(float(0.0)), vec3(float(0.0)), vec2(float(0.0)));
#line 61 0
    output_.Pos = mWorldViewProjection * input_.Pos;
#line 62 0
    output_.Norm = mat3(mWorld) * input_.Norm;
#line 63 0
    output_.Tex = input_.Tex;
#line 64 0
    return output_;
}

void main()
{
    VS_INPUT fx_arg0;
    fx_arg0.Pos = a_POSITION0;
    fx_arg0.Norm = a_NORMAL0;
    fx_arg0.Tex = a_TEXCOORD0;
    PS_INPUT fx_result = VS(fx_arg0);
    vec4 fx_position = fx_result.Pos;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Norm;
    v_TEXCOORD1 = fx_result.Tex;
}
