// Macros.fxh -- profile selection and declaration helpers shared by the basiceffect family.
#ifndef BASIC_MACROS_FXH
#define BASIC_MACROS_FXH

#if defined(SM4)
    #define VS_PROFILE vs_4_0_level_9_1
    #define PS_PROFILE ps_4_0_level_9_1
    #define POSITION_OUT SV_Position
#elif defined(OPENGL) || defined(GLSL)
    #define VS_PROFILE vs_3_0
    #define PS_PROFILE ps_3_0
    #define POSITION_OUT POSITION0
#else
    #define VS_PROFILE vs_2_0
    #define PS_PROFILE ps_2_0
    #define POSITION_OUT POSITION0
#endif

// A texture and its trilinear sampler, bound to sampler register `index`.
#define DECLARE_TEXTURE(Name, index)                                   \
    texture2D Name;                                                    \
    sampler2D Name##Sampler : register(s##index) = sampler_state      \
    {                                                                  \
        Texture = <Name>;                                              \
        MinFilter = Linear;                                            \
        MagFilter = Linear;                                            \
        MipFilter = Linear;                                            \
    }

#define SAMPLE_TEXTURE(Name, texCoord) tex2D(Name##Sampler, texCoord)

// Parameters that only one stage reads are pinned to that stage's registers.
#define VS_REGISTER(r) : register(vs, r)
#define PS_REGISTER(r) : register(ps, r)

#define TECHNIQUE(name, vsname, psname)                                \
    technique name                                                     \
    {                                                                  \
        pass                                                           \
        {                                                              \
            VertexShader = compile VS_PROFILE vsname();                \
            PixelShader = compile PS_PROFILE psname();                 \
        }                                                              \
    }

#endif // BASIC_MACROS_FXH
