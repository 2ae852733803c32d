#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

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
    normalMap = normalize(input_.WorldToTangentSpace * normalMap);
#line 78 0
    vec4 normal = vec4(normalMap, 1.0);
#line 80 0
    vec4 diffuse = vec4(fx_saturate(dot(-LightDirection, normal.xyz)));
#line 81 0
    vec4 reflect_ = normalize(vec4(2) * diffuse * normal - vec4(LightDirection, 1.0));
#line 82 0
    vec4 specular = vec4(pow(fx_saturate(dot(reflect_.xyz, input_.View)), 32.0));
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
