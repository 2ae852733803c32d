#version 330 core

uniform float Single;
uniform vec2 Pair;
uniform vec3 Direction;
uniform vec2 Scale2;
uniform vec4 Color;
uniform ivec3 Cells;
uniform uvec2 Size;
uniform bvec4 Channels;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 17 0
vec4 VectorPS(vec2 texCoord)
{
#line 19 0
    vec2 texel = texCoord * vec2(Size);
#line 20 0
    vec2 grid = floor(texCoord * vec2(Cells.xy)) / vec2(Cells.xy);
#line 21 0
    vec3 lit = Direction * vec3(Single) + vec3(Pair * Scale2, 0.0);
#line 22 0
    vec4 masked = Color * vec4(Channels);
#line 23 0
    return masked * vec4(lit + vec3(grid, 0.0) + texel.xyx * vec3(0.0), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = VectorPS(fx_arg0);
    o_COLOR0 = fx_result;
}
