#version 330 core

uniform sampler2D SharpSampler;
uniform sampler2D SmoothSampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 28 0
vec4 SharedPS(vec2 texCoord)
{
#line 30 0
    return texCoord.x < 0.5 ? texture(SharpSampler, texCoord) : texture(SmoothSampler, texCoord);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = SharedPS(fx_arg0);
    o_COLOR0 = fx_result;
}
