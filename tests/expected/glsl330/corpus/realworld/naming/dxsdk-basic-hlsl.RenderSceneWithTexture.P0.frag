#version 330 core

struct VS_OUTPUT
{
    vec4 Position;
    vec4 Diffuse;
    vec2 TextureUV;
};

uniform sampler2D MeshTextureSampler;

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 72 0
vec4 ScenePS(VS_OUTPUT In, bool bTexture)
{
#line 74 0
    vec4 vColor = In.Diffuse;
#line 75 0
    if (bTexture)
    {
#line 76 0
        vColor *= texture(MeshTextureSampler, In.TextureUV);
    }
#line 77 0
    return vColor;
}

void main()
{
    VS_OUTPUT fx_arg0;
    bool fx_arg1;
    fx_arg1 = true;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Diffuse = v_COLOR0;
    fx_arg0.TextureUV = v_TEXCOORD0;
    vec4 fx_result = ScenePS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
