#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct OutputVS
{
    vec4 posH;
    vec4 diffuse;
    vec2 tex0;
};

uniform mat4 gWorld;
uniform mat4 gWVP;
uniform mat4 gFinalXForms[35];
uniform vec3 gLightVecW;
uniform vec4 gDiffuseMtrl;
uniform vec4 gAmbientMtrl;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
layout(location = 3) in float a_BLENDWEIGHT0;
layout(location = 4) in vec4 a_BLENDINDICES0;
out vec4 v_COLOR0;
out vec2 v_TEXCOORD0;

#line 36 0
OutputVS VBlend2VS(vec3 posL, vec3 normalL, vec2 tex0, float weight0, ivec4 boneIndex)
{
#line 42 0
    OutputVS outVS = OutputVS(vec4(float(0.0)), vec4(float(0.0)), vec2(float(0.0)));
#line 44 0
    float weight1 = 1.0 - weight0;
#line 45 0
    mat4 bone0 = gFinalXForms[boneIndex[0]];
#line 46 0
    mat4 bone1 = gFinalXForms[boneIndex[1]];
#line 48 0
    vec4 p = vec4(weight0) * (bone0 * vec4(posL, 1.0)) + vec4(weight1) * (bone1 * vec4(posL, 1.0));
#line 49 0
    p.w = 1.0;
#line 50 0
    vec3 n = vec3(weight0) * (bone0 * vec4(normalL, 0.0)).xyz + vec3(weight1) * (bone1 * vec4(normalL, 0.0)).xyz;
#line 52 0
    vec3 normalW = fx_normalize((gWorld * vec4(n, 0.0)).xyz);
#line 53 0
    float s = max(dot(-fx_normalize(gLightVecW), normalW), 0.0);
#line 55 0
    outVS.posH = gWVP * p;
#line 56 0
    outVS.diffuse = vec4(gAmbientMtrl.rgb + vec3(s) * gDiffuseMtrl.rgb, gDiffuseMtrl.a);
#line 57 0
    outVS.tex0 = tex0;
#line 58 0
    return outVS;
}

void main()
{
    vec3 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    float fx_arg3;
    ivec4 fx_arg4;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    fx_arg3 = a_BLENDWEIGHT0;
    fx_arg4 = ivec4(a_BLENDINDICES0);
    OutputVS fx_result = VBlend2VS(fx_arg0, fx_arg1, fx_arg2, fx_arg3, fx_arg4);
    vec4 fx_position = fx_result.posH;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.diffuse;
    v_TEXCOORD0 = fx_result.tex0;
}
