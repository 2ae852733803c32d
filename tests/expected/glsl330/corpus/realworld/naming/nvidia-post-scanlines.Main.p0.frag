#version 330 core

float fx_fmod(float a, float b) { return a - b * trunc(a / b); }
vec2 fx_fmod(vec2 a, vec2 b) { return a - b * trunc(a / b); }
vec3 fx_fmod(vec3 a, vec3 b) { return a - b * trunc(a / b); }
vec4 fx_fmod(vec4 a, vec4 b) { return a - b * trunc(a / b); }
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

struct QuadVertexOutput
{
    vec4 Position;
    vec2 UV;
};

uniform vec2 ViewportPixelSize;
uniform float LineDarkness;
uniform float Curvature;
uniform sampler2D SceneSampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 76 0
vec4 scanlinesPS(QuadVertexOutput IN)
{
#line 79 0
    vec2 centred = IN.UV * vec2(2) - vec2(1);
#line 80 0
    vec2 bent = centred * vec2(1.0 + Curvature * dot(centred, centred));
#line 81 0
    vec2 uv = bent * vec2(0.5) + vec2(0.5);
#line 82 0
    float inside = fx_all(lessThanEqual(abs(bent), vec2(1))) ? 1.0 : 0.0;
#line 84 0
    vec3 scene = texture(SceneSampler, uv).rgb;
#line 85 0
    vec2 pixel = uv * ViewportPixelSize;
#line 86 0
    float column = fx_fmod(floor(pixel.x), 3.0);
#line 87 0
    vec3 mask = column < 1.0 ? vec3(1, 0.6, 0.6) : column < 2.0 ? vec3(0.6, 1, 0.6) : vec3(0.6, 0.6, 1);
#line 88 0
    float scan = fx_fmod(floor(pixel.y), 2.0) < 1.0 ? 1.0 : 1.0 - LineDarkness;
#line 90 0
    return vec4(scene * mask * vec3(scan) * vec3(inside), 1);
}

void main()
{
    QuadVertexOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.UV = v_TEXCOORD0;
    vec4 fx_result = scanlinesPS(fx_arg0);
    o_COLOR0 = fx_result;
}
