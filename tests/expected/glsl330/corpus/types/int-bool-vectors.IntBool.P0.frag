#version 330 core

bool fx_any(bool x) { return x; }
bool fx_any(float x) { return x != float(0); }
bool fx_any(int x) { return x != int(0); }
bool fx_any(uint x) { return x != uint(0); }
bool fx_any(bvec2 x) { return any(x); }
bool fx_any(vec2 x) { return any(notEqual(x, vec2(0))); }
bool fx_any(ivec2 x) { return any(notEqual(x, ivec2(0))); }
bool fx_any(uvec2 x) { return any(notEqual(x, uvec2(0))); }
bool fx_any(bvec3 x) { return any(x); }
bool fx_any(vec3 x) { return any(notEqual(x, vec3(0))); }
bool fx_any(ivec3 x) { return any(notEqual(x, ivec3(0))); }
bool fx_any(uvec3 x) { return any(notEqual(x, uvec3(0))); }
bool fx_any(bvec4 x) { return any(x); }
bool fx_any(vec4 x) { return any(notEqual(x, vec4(0))); }
bool fx_any(ivec4 x) { return any(notEqual(x, ivec4(0))); }
bool fx_any(uvec4 x) { return any(notEqual(x, uvec4(0))); }
bool fx_all(bool x) { return x; }
bool fx_all(float x) { return x != float(0); }
bool fx_all(int x) { return x != int(0); }
bool fx_all(uint x) { return x != uint(0); }
bool fx_all(bvec2 x) { return all(x); }
bool fx_all(vec2 x) { return all(notEqual(x, vec2(0))); }
bool fx_all(ivec2 x) { return all(notEqual(x, ivec2(0))); }
bool fx_all(uvec2 x) { return all(notEqual(x, uvec2(0))); }
bool fx_all(bvec3 x) { return all(x); }
bool fx_all(vec3 x) { return all(notEqual(x, vec3(0))); }
bool fx_all(ivec3 x) { return all(notEqual(x, ivec3(0))); }
bool fx_all(uvec3 x) { return all(notEqual(x, uvec3(0))); }
bool fx_all(bvec4 x) { return all(x); }
bool fx_all(vec4 x) { return all(notEqual(x, vec4(0))); }
bool fx_all(ivec4 x) { return all(notEqual(x, ivec4(0))); }
bool fx_all(uvec4 x) { return all(notEqual(x, uvec4(0))); }

uniform ivec2 GridSize;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 IntBoolPS(vec2 texCoord)
{
#line 12 0
    ivec2 cell = ivec2(texCoord * vec2(GridSize));
#line 13 0
    ivec2 twice = cell * ivec2(2) + ivec2(1, 0);
#line 14 0
    bvec2 inside = lessThan(texCoord, vec2(0.5, 0.5));
#line 15 0
    bvec3 bright = greaterThan(vec3(texCoord, 0.5), vec3(0.25));
#line 16 0
    bool edge = fx_any(equal(cell, ivec2(0, 0))) || fx_all(inside);
#line 17 0
    vec3 color = vec3(bright) * vec3(edge ? 0.5 : 1.0);
#line 18 0
    return vec4(color, float(twice.x + twice.y) / 32.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = IntBoolPS(fx_arg0);
    o_COLOR0 = fx_result;
}
