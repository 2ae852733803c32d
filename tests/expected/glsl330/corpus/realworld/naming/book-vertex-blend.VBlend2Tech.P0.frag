#version 330 core

uniform sampler2D TexS;

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 61 0
vec4 VBlend2PS(vec4 diffuse, vec2 tex0)
{
#line 63 0
    return texture(TexS, tex0) * diffuse;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = v_COLOR0;
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = VBlend2PS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
