#version 330 core

uniform int Channel;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 SwitchPS(vec4 position, vec2 texCoord)
{
#line 12 0
    vec4 color = vec4(0.0, 0.0, 0.0, 1.0);
#line 13 0
    switch (Channel)
    {
    case 0:
#line 16 0
        color.r = texCoord.x;
#line 17 0
        break;
    case 1:
    case 2:
#line 20 0
        color.g = texCoord.y;
#line 21 0
        break;
    default:
#line 23 0
        color.b = 1.0;
#line 24 0
        break;
    }
#line 26 0
    return color;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = SwitchPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
