#version 330 core

uniform vec4 Weights[3];

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 18 0
vec4 IndexPS(vec3 normal)
{
#line 20 0
    vec3 n = normalize(normal);
#line 21 0
    vec4 color = vec4(0);
#line 22 0
    for (int i = 0; i < 3; i++)
    {
#line 24 0
        color[i] = n[i] * Weights[i][i] + Weights[i].w;
    }
#line 26 0
    color[3] = 1.0;
#line 27 0
    return color;
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = IndexPS(fx_arg0);
    o_COLOR0 = fx_result;
}
