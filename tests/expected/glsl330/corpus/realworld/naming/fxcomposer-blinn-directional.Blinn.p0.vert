#version 330 core

struct a2v
{
    vec4 pos;
    vec3 nrm;
};
struct v2f
{
    vec4 hpos;
    vec3 nrm;
    vec3 eye;
};

uniform mat4 wvp;
uniform mat4 worldMatrix;
uniform mat4 normalMatrix;
uniform mat4 viewInv;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 60 0
v2f blinnVS(a2v IN)
{
#line 62 0
    v2f OUT;
#line 63 0
    OUT.hpos = wvp * IN.pos;
#line 64 0
    OUT.nrm = (normalMatrix * vec4(IN.nrm, 0)).xyz;
#line 65 0
    OUT.eye = viewInv[3].xyz - (worldMatrix * IN.pos).xyz;
#line 66 0
    return OUT;
}

void main()
{
    a2v fx_arg0;
    fx_arg0.pos = a_POSITION0;
    fx_arg0.nrm = a_NORMAL0;
    v2f fx_result = blinnVS(fx_arg0);
    vec4 fx_position = fx_result.hpos;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.nrm;
    v_TEXCOORD1 = fx_result.eye;
}
