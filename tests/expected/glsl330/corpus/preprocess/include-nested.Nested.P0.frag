#version 330 core

uniform float GreyAmount;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 2 3
vec3 Desaturate(vec3 color, float amount)
{
#line 4 3
    float luma = dot(color, vec3(0.299, 0.587, 0.114));
#line 5 3
    return mix(color, vec3(luma), vec3(amount));
}
#line 6 0
vec4 GreyPS(vec2 texCoord)
{
#line 8 0
    vec3 color = vec3(texCoord, 1.0 - texCoord.x);
#line 9 0
    return vec4(Desaturate(color, GreyAmount), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = GreyPS(fx_arg0);
    o_COLOR0 = fx_result;
}
