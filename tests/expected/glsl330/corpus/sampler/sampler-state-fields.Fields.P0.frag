#version 330 core

uniform sampler2D DiffuseSampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 26 0
vec4 FieldsPS(vec2 texCoord)
{
#line 28 0
    return texture(DiffuseSampler, texCoord * vec2(4.0));
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = FieldsPS(fx_arg0);
    o_COLOR0 = fx_result;
}
