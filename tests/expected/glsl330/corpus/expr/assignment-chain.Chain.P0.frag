#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 ChainPS(vec2 texCoord)
{
#line 11 0
    float r;
    float g;
    float b;
#line 12 0
    r = g = b = texCoord.x;
#line 13 0
    vec4 color;
#line 14 0
    color.a = (color.rgb = vec3(r, g, b * texCoord.y)).g;
#line 15 0
    return color;
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ChainPS(fx_arg0);
    o_COLOR0 = fx_result;
}
