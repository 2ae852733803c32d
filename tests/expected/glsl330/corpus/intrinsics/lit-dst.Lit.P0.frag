#version 330 core

vec4 fx_lit(float n_dot_l, float n_dot_h, float m) { return vec4(1.0, max(n_dot_l, 0.0), (n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : pow(n_dot_h, m), 1.0); }

uniform vec3 LightDirection;
uniform vec3 EyeDirection;
uniform float SpecularPower;
uniform vec4 Attenuation;

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 13 0
vec4 LitPS(vec3 normal)
{
#line 15 0
    vec3 n = normalize(normal);
#line 16 0
    vec3 h = normalize(-LightDirection - EyeDirection);
#line 17 0
    vec4 coefficients = fx_lit(dot(n, -LightDirection), dot(n, h), SpecularPower);
#line 18 0
    vec4 distanceVector = vec4(1.0, vec4(4.0, 4.0, 4.0, 4.0).y * vec4(0.5, 0.5, 0.5, 0.5).y, vec4(4.0, 4.0, 4.0, 4.0).z, vec4(0.5, 0.5, 0.5, 0.5).w);
#line 19 0
    float falloff = 1.0 / dot(distanceVector, Attenuation);
#line 20 0
    return vec4(vec3((coefficients.y + coefficients.z) * falloff) * vec3(1.0, 1.0, 1.0), 1.0);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = LitPS(fx_arg0);
    o_COLOR0 = fx_result;
}
