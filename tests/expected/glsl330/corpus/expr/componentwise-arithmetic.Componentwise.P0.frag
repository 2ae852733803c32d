#version 330 core

uniform mat3 Weights;
uniform mat3 Mask;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 ComponentPS(vec2 texCoord)
{
#line 13 0
    mat3 blended = matrixCompMult(Weights, Mask) + mat3(vec3(0.5), vec3(0.5), vec3(0.5));
#line 14 0
    mat3 scaled = blended / mat3(vec3(2.0), vec3(2.0), vec3(2.0)) - matrixCompMult(Mask, mat3(vec3(texCoord.x), vec3(texCoord.x), vec3(texCoord.x)));
#line 15 0
    vec3 v = vec3(texCoord, 1.0) * vec3(2.0, 3.0, 4.0) / vec3(4.0, 3.0, 2.0);
#line 16 0
    return vec4(scaled[0] + scaled[1] * v + scaled[2] - v, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ComponentPS(fx_arg0);
    o_COLOR0 = fx_result;
}
