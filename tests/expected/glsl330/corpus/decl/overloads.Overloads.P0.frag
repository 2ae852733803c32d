#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 4 0
float Luma(vec3 color)
{
    return dot(color, vec3(0.299, 0.587, 0.114));
}
#line 5 0
float Luma(vec4 color)
{
    return Luma(color.rgb) * color.a;
}
#line 6 0
float Luma(float r, float g, float b)
{
    return Luma(vec3(r, g, b));
}
#line 13 0
vec4 OverloadPS(vec2 texCoord)
{
#line 15 0
    vec4 color = vec4(texCoord, 0.5, 0.75);
#line 16 0
    float a = Luma(color.rgb);
#line 17 0
    float b = Luma(color);
#line 18 0
    float c = Luma(texCoord.x, texCoord.y, 0.5);
#line 19 0
    return vec4(a, b, c, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = OverloadPS(fx_arg0);
    o_COLOR0 = fx_result;
}
