#version 330 core

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord;
    vec2 LightmapCoord;
    vec4 FlatColor;
    vec2 ScreenCoord;
};

uniform mat4 WorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 2) in vec2 a_TEXCOORD1;
layout(location = 3) in vec4 a_COLOR0;
out vec2 v_TEXCOORD0;
centroid out vec2 v_TEXCOORD1;
flat out vec4 v_COLOR0;
noperspective out vec2 v_TEXCOORD2;

#line 13 0
VSOutput InterpVS(vec4 position, vec2 texCoord, vec2 lightmap, vec4 color)
{
#line 16 0
    VSOutput output_;
#line 17 0
    output_.Position = WorldViewProjection * position;
#line 18 0
    output_.TexCoord = texCoord;
#line 19 0
    output_.LightmapCoord = lightmap;
#line 20 0
    output_.FlatColor = color;
#line 21 0
    output_.ScreenCoord = output_.Position.xy / vec2(output_.Position.w);
#line 22 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    vec2 fx_arg2;
    vec4 fx_arg3;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_TEXCOORD0;
    fx_arg2 = a_TEXCOORD1;
    fx_arg3 = a_COLOR0;
    VSOutput fx_result = InterpVS(fx_arg0, fx_arg1, fx_arg2, fx_arg3);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TexCoord;
    v_TEXCOORD1 = fx_result.LightmapCoord;
    v_COLOR0 = fx_result.FlatColor;
    v_TEXCOORD2 = fx_result.ScreenCoord;
}
