#version 330 core

int fx_imod(int a, int b) { int z = int(b == 0); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec2 fx_imod(ivec2 a, ivec2 b) { ivec2 z = ivec2(equal(b, ivec2(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec3 fx_imod(ivec3 a, ivec3 b) { ivec3 z = ivec3(equal(b, ivec3(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec4 fx_imod(ivec4 a, ivec4 b) { ivec4 z = ivec4(equal(b, ivec4(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }

struct VSOutput
{
    vec4 Position;
    vec4 Color;
};

uniform mat4 ViewProjection;
uniform mat4 Instances[8];
uniform vec4 Palette[4];

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in float a_TEXCOORD1;
out vec4 v_COLOR0;

#line 24 0
VSOutput ArrayVS(vec4 position, float instance)
{
#line 26 0
    VSOutput output_;
#line 27 0
    int index = int(instance);
#line 28 0
    output_.Position = ViewProjection * (Instances[index] * position);
#line 29 0
    output_.Color = Palette[fx_imod(index, 4)];
#line 30 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    float fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_TEXCOORD1;
    VSOutput fx_result = ArrayVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Color;
}
