#version 330 core

struct OutputVS
{
    vec4 posH;
    vec3 normalW;
    vec3 toEyeW;
    vec2 tex0;
};

uniform mat4 gWorld;
uniform mat4 gWorldInvTrans;
uniform mat4 gWVP;
uniform vec3 gEyePosW;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec2 v_TEXCOORD2;

#line 45 0
OutputVS PhongVS(vec3 posL, vec3 normalL, vec2 tex0)
{
#line 47 0
    OutputVS outVS = OutputVS(vec4(float(0.0)), vec3(float(0.0)), vec3(float(0.0)), vec2(float(0.0)));
#line 50 0
    outVS.normalW = (gWorldInvTrans * vec4(normalL, 0.0)).xyz;
#line 52 0
    vec3 posW = (gWorld * vec4(posL, 1.0)).xyz;
#line 53 0
    outVS.toEyeW = gEyePosW - posW;
#line 54 0
    outVS.posH = gWVP * vec4(posL, 1.0);
#line 55 0
    outVS.tex0 = tex0;
#line 57 0
    return outVS;
}

void main()
{
    vec3 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    OutputVS fx_result = PhongVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.posH;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.normalW;
    v_TEXCOORD1 = fx_result.toEyeW;
    v_TEXCOORD2 = fx_result.tex0;
}
