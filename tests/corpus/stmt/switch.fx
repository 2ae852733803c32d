// switch with case, default, fall-through and break (SM4).
float4x4 WorldViewProjection;
int Channel = 1;

float4 SwitchVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : SV_Position
{
    return mul(position, WorldViewProjection);
}

float4 SwitchPS(float4 position : SV_Position, float2 texCoord : TEXCOORD0) : SV_Target
{
    float4 color = float4(0.0, 0.0, 0.0, 1.0);
    switch (Channel)
    {
    case 0:
        color.r = texCoord.x;
        break;
    case 1:
    case 2:
        color.g = texCoord.y;
        break;
    default:
        color.b = 1.0;
        break;
    }
    return color;
}

technique Switch
{
    pass P0
    {
        VertexShader = compile vs_4_0 SwitchVS();
        PixelShader = compile ps_4_0 SwitchPS();
    }
}
