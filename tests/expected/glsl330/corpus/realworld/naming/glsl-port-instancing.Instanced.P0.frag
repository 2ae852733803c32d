#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VertexOut
{
    vec4 Position;
    vec2 TexCoords;
    vec3 Normal;
    float Dust;
};

uniform vec3 lightDir;
uniform sampler2D diffuseSampler;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in float v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 54 0
vec4 frag(VertexOut i)
{
#line 56 0
    vec3 rock = texture(diffuseSampler, i.TexCoords).rgb;
#line 57 0
    float light = max(dot(fx_normalize(i.Normal), -fx_normalize(lightDir)), 0.0) * 0.85 + 0.15;
#line 58 0
    vec3 dust = vec3(0.35, 0.3, 0.28);
#line 59 0
    return vec4(mix(rock * vec3(light), dust, vec3(i.Dust)), 1.0);
}

void main()
{
    VertexOut fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoords = v_TEXCOORD0;
    fx_arg0.Normal = v_TEXCOORD1;
    fx_arg0.Dust = v_TEXCOORD2;
    vec4 fx_result = frag(fx_arg0);
    o_COLOR0 = fx_result;
}
