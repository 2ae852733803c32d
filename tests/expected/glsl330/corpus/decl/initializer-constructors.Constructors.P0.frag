#version 330 core

uniform vec4 AmbientColor;
uniform vec2 Offset;
uniform mat3 Zero3;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 18 0
vec4 CtorPS(vec2 texCoord)
{
#line 20 0
    vec3 tinted = Zero3 * vec3(texCoord + Offset, 1.0) + AmbientColor.rgb;
#line 21 0
    return vec4(tinted, AmbientColor.a);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = CtorPS(fx_arg0);
    o_COLOR0 = fx_result;
}
