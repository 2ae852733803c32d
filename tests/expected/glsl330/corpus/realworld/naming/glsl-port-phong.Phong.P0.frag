#version 330 core

float fx_pow(float x, float y) { return isnan(x) || isnan(y) || x < 0.0 ? uintBitsToFloat(0x7fc00000u) : y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : uintBitsToFloat(0x7f800000u)) : pow(x, y); }
vec2 fx_pow(vec2 x, vec2 y) { return vec2(fx_pow(x.x, y.x), fx_pow(x.y, y.y)); }
vec3 fx_pow(vec3 x, vec3 y) { return vec3(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z)); }
vec4 fx_pow(vec4 x, vec4 y) { return vec4(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z), fx_pow(x.w, y.w)); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VertexOut
{
    vec4 Position;
    vec3 FragPos;
    vec3 Normal;
};

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
float ambientStrength = 0.1;
float specularStrength = 0.5;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 46 0
vec4 frag(VertexOut i)
{
#line 48 0
    vec3 ambient = vec3(ambientStrength) * lightColor;
#line 50 0
    vec3 norm = fx_normalize(i.Normal);
#line 51 0
    vec3 lightDir = fx_normalize(lightPos - i.FragPos);
#line 52 0
    float diff = max(dot(norm, lightDir), 0.0);
#line 53 0
    vec3 diffuse = vec3(diff) * lightColor;
#line 55 0
    vec3 viewDir = fx_normalize(viewPos - i.FragPos);
#line 56 0
    vec3 reflectDir = reflect(-lightDir, norm);
#line 57 0
    float spec = fx_pow(max(dot(viewDir, reflectDir), 0.0), 32.0);
#line 58 0
    vec3 specular = vec3(specularStrength * spec) * lightColor;
#line 60 0
    return vec4((ambient + diffuse + specular) * objectColor, 1.0);
}

void main()
{
    VertexOut fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.FragPos = v_TEXCOORD0;
    fx_arg0.Normal = v_TEXCOORD1;
    vec4 fx_result = frag(fx_arg0);
    o_COLOR0 = fx_result;
}
