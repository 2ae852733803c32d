#version 330 core

uniform bool UseDetail;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 BranchPS(vec2 texCoord)
{
#line 12 0
    vec4 color = vec4(texCoord, 0.5, 1.0);
#line 13 0
    if (UseDetail)
    {
#line 16 0
        color.rgb *= vec3(0.5 + 0.5 * sin(texCoord.x * 40.0));
    }
#line 18 0
    if (texCoord.y > 0.5)
    {
#line 20 0
        color.a = 0.5;
    }
    else
    {
#line 22 0
        color.a = 1.0;
    }
#line 23 0
    return color;
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = BranchPS(fx_arg0);
    o_COLOR0 = fx_result;
}
