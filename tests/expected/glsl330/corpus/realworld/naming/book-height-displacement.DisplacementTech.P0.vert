#version 330 core

vec4 fx_tex2Dlod(sampler2D s, vec4 t) { return textureLod(s, t.xy, t.w); }

struct OutputVS
{
    vec4 posH;
    vec3 normalW;
    float height;
};

uniform mat4 gWorld;
uniform mat4 gWVP;
uniform float gDisplaceScale;
uniform sampler2D HeightS;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec3 v_TEXCOORD0;
out float v_TEXCOORD1;

#line 34 0
OutputVS DisplaceVS(vec3 posL, vec3 normalL, vec2 tex0)
{
#line 36 0
    OutputVS outVS = OutputVS(vec4(float(0.0)), vec3(float(0.0)), float(float(0.0)));
#line 39 0
    float h = fx_tex2Dlod(HeightS, vec4(tex0, 0.0, 0.0)).r;
#line 40 0
    vec3 displaced = posL + normalL * vec3(h) * vec3(gDisplaceScale);
#line 42 0
    outVS.posH = gWVP * vec4(displaced, 1.0);
#line 43 0
    outVS.normalW = (gWorld * vec4(normalL, 0.0)).xyz;
#line 44 0
    outVS.height = h;
#line 45 0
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
    OutputVS fx_result = DisplaceVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.posH;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.normalW;
    v_TEXCOORD1 = fx_result.height;
}
