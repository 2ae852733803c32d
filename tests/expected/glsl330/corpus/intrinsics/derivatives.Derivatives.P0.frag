#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

uniform float GridScale;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 DerivPS(vec2 texCoord)
{
#line 12 0
    vec2 grid = texCoord * vec2(GridScale);
#line 13 0
    vec2 width = fwidth(grid);
#line 14 0
    vec2 slope = abs(dFdx(grid)) + abs(dFdy(grid));
#line 15 0
    vec2 lines = fx_saturate(abs(fract(grid - vec2(0.5)) - vec2(0.5)) / width);
#line 16 0
    float gridLine = 1.0 - min(lines.x, lines.y);
#line 17 0
    return vec4(vec3(gridLine), 1.0) + vec4(slope, 0.0, 0.0) * vec4(0.01);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = DerivPS(fx_arg0);
    o_COLOR0 = fx_result;
}
