#version 330 core

uniform uint Flags;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 BitsPS(vec4 position, vec2 texCoord)
{
#line 12 0
    uvec2 pixel = uvec2(position.xy);
#line 13 0
    uint pattern = (pixel.x ^ pixel.y) & 7u;
#line 14 0
    uint shifted = Flags << 2u | Flags >> 1u;
#line 15 0
    int inverted = ~int(pattern);
#line 16 0
    uint packed_ = pattern;
#line 17 0
    packed_ <<= 4u;
#line 18 0
    packed_ |= Flags & 15u;
#line 19 0
    packed_ ^= 48u;
#line 20 0
    packed_ >>= 1u;
#line 21 0
    packed_ &= 255u;
#line 22 0
    return vec4(float(pattern) / 7.0, bool(shifted & 1u) ? 1.0 : 0.0, float(inverted & 3) / 3.0, float(packed_) / 255.0);
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = BitsPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
