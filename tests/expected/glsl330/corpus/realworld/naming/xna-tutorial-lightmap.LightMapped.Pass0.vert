#version 330 core

struct LMVertexToPixel
{
    vec4 Position;
    vec2 TextureCoords;
    vec2 LightMapCoords;
};

uniform mat4 xWorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 2) in vec2 a_TEXCOORD1;
out vec2 v_TEXCOORD0;
out vec2 v_TEXCOORD1;

#line 35 0
LMVertexToPixel LightMappedVS(vec4 inPos, vec2 inTexCoords, vec2 inLightMapCoords)
{
#line 37 0
    LMVertexToPixel Output = LMVertexToPixel(vec4(float(0.0)), vec2(float(0.0)), vec2(float(0.0)));
#line 39 0
    Output.Position = xWorldViewProjection * inPos;
#line 40 0
    Output.TextureCoords = inTexCoords * vec2(3);
#line 41 0
    Output.LightMapCoords = inLightMapCoords;
#line 43 0
    return Output;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_TEXCOORD0;
    fx_arg2 = a_TEXCOORD1;
    LMVertexToPixel fx_result = LightMappedVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TextureCoords;
    v_TEXCOORD1 = fx_result.LightMapCoords;
}
