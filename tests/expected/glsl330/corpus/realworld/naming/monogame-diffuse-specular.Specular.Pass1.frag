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
    vec3 Normal;
    vec2 TextureCoordinate;
};

uniform vec3 LightDirection;
uniform vec3 ViewVector;
uniform vec4 AmbientColor;
uniform float AmbientIntensity;
uniform float Shininess;
uniform float SpecularIntensity;
uniform sampler2D textureSampler;

in vec3 v_TEXCOORD0;
in vec2 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 65 0
vec4 MainPS(VertexShaderOutput input_)
{
#line 67 0
    vec3 normal = fx_normalize(input_.Normal);
#line 68 0
    vec3 light = fx_normalize(LightDirection);
#line 69 0
    float diffuse = fx_saturate(dot(normal, -light));
#line 72 0
    vec3 reflection = reflect(light, normal);
#line 73 0
    float specular = fx_pow(fx_saturate(dot(reflection, -fx_normalize(ViewVector))), Shininess) * SpecularIntensity;
#line 75 0
    vec4 texel = texture(textureSampler, input_.TextureCoordinate);
#line 76 0
    vec3 color = texel.rgb * (vec3(diffuse) + AmbientColor.rgb * vec3(AmbientIntensity)) + vec3(specular);
#line 77 0
    return vec4(fx_saturate(color), 1);
}

void main()
{
    VertexShaderOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Normal = v_TEXCOORD0;
    fx_arg0.TextureCoordinate = v_TEXCOORD1;
    vec4 fx_result = MainPS(fx_arg0);
    o_COLOR0 = fx_result;
}
