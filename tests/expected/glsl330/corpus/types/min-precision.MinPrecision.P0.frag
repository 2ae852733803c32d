#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 MinPS(vec4 position, vec2 texCoord)
{
#line 11 0
    vec2 uv = texCoord;
#line 12 0
    float scale = 2.0;
#line 13 0
    int steps = 4;
#line 14 0
    uint mask = 1u;
#line 15 0
    vec2 cells = floor(uv * vec2(scale) * vec2(steps)) / vec2(steps);
#line 16 0
    return vec4(cells, float(mask), 1.0);
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = MinPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
