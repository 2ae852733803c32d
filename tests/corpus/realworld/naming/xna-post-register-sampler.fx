//-----------------------------------------------------------------------------
// xna-post-register-sampler.fx
//
// An XNA 3.1 post-processing effect: the game draws the scene into a render
// target and then draws that target with SpriteBatch and this effect, so the
// pixel shader reads SpriteBatch's texture through sampler register s0 and
// there is no texture parameter at all. It warms the image and adds a soft
// vignette with a little film grain.
//-----------------------------------------------------------------------------

sampler TextureSampler : register(s0);

float Warmth = 0.15;
float VignetteStrength = 0.7;
float GrainAmount = 0.04;


float4 PixelShaderFunction(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 color = tex2D(TextureSampler, texCoord);

    // Shift towards orange: more red, less blue.
    color.rgb += float3(Warmth, Warmth * 0.4, -Warmth);

    float2 offset = texCoord - 0.5;
    color.rgb *= 1 - VignetteStrength * dot(offset, offset) * 1.6;

    // A fixed grain from a hash of the texture coordinate.
    float grain = frac(sin(dot(texCoord, float2(57.3, 21.9))) * 731.0) - 0.5;
    color.rgb += grain * GrainAmount;

    return saturate(color);
}


technique Warm
{
    pass Pass1
    {
        PixelShader = compile ps_2_0 PixelShaderFunction();
    }
}
