#version 330 core

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord;
    vec2 LightmapCoord;
    vec4 FlatColor;
    vec2 ScreenCoord;
};

in vec2 v_TEXCOORD0;
centroid in vec2 v_TEXCOORD1;
flat in vec4 v_COLOR0;
noperspective in vec2 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 25 0
vec4 InterpPS(VSOutput input_)
{
#line 27 0
    vec2 mixed = input_.TexCoord * input_.LightmapCoord + input_.ScreenCoord * vec2(0.1);
#line 28 0
    return input_.FlatColor * vec4(mixed, 1.0, 1.0);
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoord = v_TEXCOORD0;
    fx_arg0.LightmapCoord = v_TEXCOORD1;
    fx_arg0.FlatColor = v_COLOR0;
    fx_arg0.ScreenCoord = v_TEXCOORD2;
    vec4 fx_result = InterpPS(fx_arg0);
    o_COLOR0 = fx_result;
}
