#version 330 core

uniform float Time;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 13 0
vec4 TrigPS(vec2 texCoord)
{
#line 15 0
    vec2 centred = texCoord * vec2(2.0) - vec2(1.0);
#line 16 0
    float angle = atan(centred.y, centred.x);
#line 17 0
    float turns = degrees(angle) / 360.0 + radians(90.0) * 0.0;
#line 18 0
    float wave = sin(angle * 6.0) * cos(Time) + tan(0.25);
#line 19 0
    float inverse_ = asin(centred.x * 0.5) + acos(centred.y * 0.5) + atan(centred.x);
#line 20 0
    float hyper = sinh(0.5) + cosh(0.5) + tanh(centred.y);
#line 21 0
    return vec4(fract(turns), wave * 0.5 + 0.5, fract(inverse_ + hyper), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = TrigPS(fx_arg0);
    o_COLOR0 = fx_result;
}
