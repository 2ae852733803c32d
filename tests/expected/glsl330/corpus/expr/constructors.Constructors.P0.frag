#version 330 core

uniform float Angle;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 CtorPS(vec2 texCoord)
{
#line 12 0
    float s = sin(Angle);
#line 13 0
    float c = cos(Angle);
#line 14 0
    mat2 rotation = mat2(c, -s, s, c);
#line 15 0
    vec2 turned = rotation * (texCoord - vec2(0.5)) + vec2(0.5);
#line 16 0
    mat3 basis = mat3(vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), vec3(turned, 1.0));
#line 17 0
    vec3 v3 = vec3(turned, 0.25);
#line 18 0
    vec4 v4 = vec4(v3.xy, vec2(0.5, 1.0));
#line 19 0
    vec4 wide = vec4(vec2(s, c), turned);
#line 20 0
    float one = float(1.0);
#line 21 0
    ivec2 ints = ivec2(3, 4);
#line 22 0
    return vec4(basis * v3 * vec3(one), v4.w) * vec4(0.5) + wide * vec4(0.5) * vec4(float(ints.x)) / vec4(4.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = CtorPS(fx_arg0);
    o_COLOR0 = fx_result;
}
