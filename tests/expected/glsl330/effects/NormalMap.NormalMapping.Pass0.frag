#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_pow(float x, float y) { return isnan(x) || isnan(y) || x < 0.0 ? uintBitsToFloat(0x7fc00000u) : y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : uintBitsToFloat(0x7f800000u)) : pow(x, y); }
vec2 fx_pow(vec2 x, vec2 y) { return vec2(fx_pow(x.x, y.x), fx_pow(x.y, y.y)); }
vec3 fx_pow(vec3 x, vec3 y) { return vec3(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z)); }
vec4 fx_pow(vec4 x, vec4 y) { return vec4(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z), fx_pow(x.w, y.w)); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VertexShaderOutput
{
    vec4 Position;
    vec2 TexCoord;
    vec3 View;
    mat3 WorldToTangentSpace;
};

uniform vec4 AmbientColor;
uniform float AmbientIntensity;
uniform vec3 LightDirection;
uniform vec4 DiffuseColor;
uniform float DiffuseIntensity;
uniform vec4 SpecularColor;
uniform sampler2D ColorMapSampler;
uniform sampler2D NormalMapSampler;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in mat3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 72 0
vec4 PixelShaderFunction(VertexShaderOutput input_)
{
#line 74 0
    vec4 color = texture(ColorMapSampler, input_.TexCoord);
#line 76 0
    vec3 normalMap = (vec4(2.0) * texture(NormalMapSampler, input_.TexCoord) - vec4(1.0)).xyz;
#line 77 0
    normalMap = fx_normalize(input_.WorldToTangentSpace * normalMap);
#line 78 0
    vec4 normal = vec4(normalMap, 1.0);
#line 80 0
    vec4 diffuse = vec4(fx_saturate(dot(-LightDirection, normal.xyz)));
#line 81 0
    vec4 reflect_ = fx_normalize(vec4(2) * diffuse * normal - vec4(LightDirection, 1.0));
#line 82 0
    vec4 specular = vec4(fx_pow(fx_saturate(dot(reflect_.xyz, input_.View)), 32.0));
#line 84 0
    return color * AmbientColor * vec4(AmbientIntensity) + color * vec4(DiffuseIntensity) * DiffuseColor * diffuse + color * SpecularColor * specular;
}

void main()
{
    VertexShaderOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoord = v_TEXCOORD0;
    fx_arg0.View = v_TEXCOORD1;
    fx_arg0.WorldToTangentSpace = v_TEXCOORD2;
    vec4 fx_result = PixelShaderFunction(fx_arg0);
    o_COLOR0 = fx_result;
}
