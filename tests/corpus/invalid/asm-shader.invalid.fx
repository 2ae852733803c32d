// D3D9 assembly shaders are refused by name, not as a syntax error.
texture Diffuse;
sampler DiffuseSampler = sampler_state { Texture = <Diffuse>; };

technique Assembly
{
    pass P0
    {
        PixelShader = asm
        {
            ps_1_1
            tex t0
            mov r0, t0
        };
    }
}
