#version 330 core

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord;
};

uniform sampler2D AlbedoSampler;
uniform sampler2D OverlaySampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 40 0
vec4 ProfilePS(VSOutput input_)
{
#line 42 0
    vec4 albedo = texture(AlbedoSampler, input_.TexCoord);
#line 43 0
    vec4 overlay = texture(OverlaySampler, input_.TexCoord);
#line 44 0
    return mix(albedo, overlay, vec4(overlay.a));
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoord = v_TEXCOORD0;
    vec4 fx_result = ProfilePS(fx_arg0);
    o_COLOR0 = fx_result;
}
