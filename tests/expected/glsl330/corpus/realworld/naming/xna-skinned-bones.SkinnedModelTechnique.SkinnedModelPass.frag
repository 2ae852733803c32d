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

struct VS_OUTPUT
{
    vec4 Position;
    vec3 Normal;
    vec2 TexCoord;
    vec3 ToCamera;
};

uniform vec3 Light1Direction;
uniform vec3 Light1Color;
uniform vec3 Light2Direction;
uniform vec3 Light2Color;
uniform vec3 AmbientColor;
uniform sampler2D Sampler;

in vec3 v_TEXCOORD0;
in vec2 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 74 0
vec4 PixelShaderFunction(VS_OUTPUT input_)
{
#line 76 0
    vec3 normal = fx_normalize(input_.Normal);
#line 77 0
    vec3 light1 = vec3(max(-dot(normal, fx_normalize(Light1Direction)), 0.0)) * Light1Color;
#line 78 0
    vec3 light2 = vec3(max(-dot(normal, fx_normalize(Light2Direction)), 0.0)) * Light2Color;
#line 79 0
    float rim = fx_pow(1.0 - fx_saturate(dot(normal, fx_normalize(input_.ToCamera))), 4.0) * 0.5;
#line 81 0
    vec4 color = texture(Sampler, input_.TexCoord);
#line 82 0
    color.rgb *= AmbientColor + light1 + light2;
#line 83 0
    color.rgb += vec3(rim);
#line 84 0
    return color;
}

void main()
{
    VS_OUTPUT fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Normal = v_TEXCOORD0;
    fx_arg0.TexCoord = v_TEXCOORD1;
    fx_arg0.ToCamera = v_TEXCOORD2;
    vec4 fx_result = PixelShaderFunction(fx_arg0);
    o_COLOR0 = fx_result;
}
