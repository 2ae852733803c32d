#version 330 core

struct VSOutput
{
    vec4 Position;
    vec3 Normal;
    vec2 TexCoord;
};

uniform mat4 World;
uniform mat4 ViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec3 v_TEXCOORD0;
out vec2 v_TEXCOORD1;

#line 12 0
VSOutput CastVS(vec4 position, vec4 normal, vec2 texCoord)
{
#line 14 0
    VSOutput output_ = VSOutput(vec4(float(0.0)), vec3(float(0.0)), vec2(float(0.0)));
#line 15 0
    vec4 world = World * position;
#line 16 0
    output_.Position = ViewProjection * world;
#line 17 0
    output_.Normal = mat3(World) * normal.xyz;
#line 18 0
    output_.TexCoord = texCoord;
#line 19 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec4 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    VSOutput fx_result = CastVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.TexCoord;
}
