#version 330 core

vec4 fx_tex2Dlod(sampler2D s, vec4 t) { return textureLod(s, t.xy, t.w); }

struct VSOutput
{
    vec4 Position;
    float Height;
};

uniform mat4 WorldViewProjection;
uniform float HeightScale;
uniform sampler2D HeightSampler;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out float v_TEXCOORD0;

#line 21 0
VSOutput DisplaceVS(vec4 position, vec2 texCoord)
{
#line 23 0
    VSOutput output_;
#line 24 0
    float height = fx_tex2Dlod(HeightSampler, vec4(texCoord, 0.0, 0.0)).r;
#line 25 0
    position.y += height * HeightScale;
#line 26 0
    output_.Position = WorldViewProjection * position;
#line 27 0
    output_.Height = height;
#line 28 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_TEXCOORD0;
    VSOutput fx_result = DisplaceVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Height;
}
