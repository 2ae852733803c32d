//--------------------------------------------------------------------------------------
// File: d3d10-tutorial-textured.fx
//
// A textured, lit mesh in the Direct3D 10 tutorials' effect style: constant
// buffers grouped by how often the application changes them, a Texture2D with
// a SamplerState object, and a technique10. The application updates the
// buffers with its camera and light each frame.
//--------------------------------------------------------------------------------------

//--------------------------------------------------------------------------------------
// Constant Buffer Variables
//--------------------------------------------------------------------------------------
Texture2D txDiffuse;
SamplerState samLinear
{
    Filter = MIN_MAG_MIP_LINEAR;
    AddressU = Wrap;
    AddressV = Wrap;
};

cbuffer cbChangesEveryFrame
{
    matrix mWorldViewProjection;
    matrix mWorld;
};

cbuffer cbLights
{
    float4 vLightDir;
    float4 vLightColor;
};

cbuffer cbMaterial
{
    float4 vMeshColor = float4(1.0f, 0.95f, 0.9f, 1.0f);
};


//--------------------------------------------------------------------------------------
struct VS_INPUT
{
    float4 Pos : POSITION;
    float3 Norm : NORMAL;
    float2 Tex : TEXCOORD0;
};

struct PS_INPUT
{
    float4 Pos : SV_POSITION;
    float3 Norm : TEXCOORD0;
    float2 Tex : TEXCOORD1;
};


//--------------------------------------------------------------------------------------
// Vertex Shader
//--------------------------------------------------------------------------------------
PS_INPUT VS( VS_INPUT input )
{
    PS_INPUT output = (PS_INPUT)0;
    output.Pos = mul( input.Pos, mWorldViewProjection );
    output.Norm = mul( input.Norm, (float3x3)mWorld );
    output.Tex = input.Tex;
    return output;
}


//--------------------------------------------------------------------------------------
// Pixel Shader
//--------------------------------------------------------------------------------------
float4 PS( PS_INPUT input ) : SV_Target
{
    float3 normal = normalize( input.Norm );
    float diffuse = saturate( dot( normal, (float3)vLightDir ) );
    float3 light = vLightColor.rgb * diffuse + 0.2f;
    return float4( txDiffuse.Sample( samLinear, input.Tex ).rgb * vMeshColor.rgb * light, 1 );
}


//--------------------------------------------------------------------------------------
technique10 Render
{
    pass P0
    {
        SetVertexShader( CompileShader( vs_4_0, VS() ) );
        SetGeometryShader( NULL );
        SetPixelShader( CompileShader( ps_4_0, PS() ) );
    }
}
