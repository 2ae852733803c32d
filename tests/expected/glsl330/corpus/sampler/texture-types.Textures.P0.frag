#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform sampler2D GenericSampler;
uniform sampler2D RampSampler;
uniform sampler2D AlbedoSampler;
uniform sampler3D VolumeSampler;
uniform samplerCube EnvironmentSampler;

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 30 0
vec4 TexturePS(vec3 texCoord)
{
#line 32 0
    vec4 albedo = texture(AlbedoSampler, texCoord.xy) * texture(GenericSampler, texCoord.yx);
#line 33 0
    vec4 ramp = texture(RampSampler, vec2(texCoord.z, 0.5));
#line 34 0
    vec4 volume = texture(VolumeSampler, texCoord);
#line 35 0
    vec4 reflection = texture(EnvironmentSampler, fx_normalize(texCoord * vec3(2.0) - vec3(1.0)));
#line 36 0
    return albedo * ramp + volume * vec4(0.25) + reflection * vec4(0.25);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = TexturePS(fx_arg0);
    o_COLOR0 = fx_result;
}
