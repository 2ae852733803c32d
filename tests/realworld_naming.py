"""The naming corpus (`tests/corpus/realworld/naming/`): effects of ours written the way real
ones name what the host must set, one naming style each (RenderMonkey, FX Composer and SAS,
the DirectX SDK, XNA tutorials, MonoGame, GLSL ports and courses, the NVIDIA shader library,
book samples), and left unset as real files leave them: no transform, light or texture has a
value in the file.

Each `Preview` is one effect's row: its table entry (an `Effect` of `tests/realworld.py`, drawn
with every value set explicitly, as the rest of the real-world table draws; these rows are
part of `realworld_cases.EFFECTS`), the naming style, what the preview rig has to fill in to
draw it with no options, the built-in model `--strict` draws it on, and what `--strict` shows
(the rig off: nothing fills the unset values). `tests/test_preview_corpus.py` draws each with
no options at all.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tests.realworld import (
    DISAGREE,
    EYE,
    EYE4,
    IDENTITY_PALETTE,
    NORMAL_MATRIX,
    PROJECTION,
    VIEW,
    VIEW_INVERSE,
    VIEW_PROJECTION,
    VIEWS,
    WORLD,
    WORLD_INVERSE_TRANSPOSE,
    WORLD_VIEW_PROJECTION,
    Effect,
    Refusal,
    Shot,
)

# What `fxcompat render FX --strict --model M` draws (no rig: unset values stay zero).
# BLANK: the bare background (transforms only their names identify stay zero) or one flat
# colour (the lights, colours or textures it needs stay unset).
BLANK = "blank"
DRAWN = "drawn"  # it draws something of its own (its defaults suffice to shade it)
REFUSED = "refused"  # the model lacks a vertex input the rig would fill: render refuses


@dataclass(frozen=True)
class Preview:
    # One naming-corpus effect: its explicit-value table entry, its naming style, what the
    # rig must guess to draw it unaided, the `--model` `--strict` is given and what it shows.
    effect: Effect
    style: str
    exercises: str
    strict_model: str = "sphere"
    strict: str = BLANK
    missing: str = ""  # with strict = REFUSED: the vertex input the refusal names

    @property
    def name(self) -> str:
        """The effect's file name without `.fx` (its golden's name)."""
        return self.effect.path.rsplit("/", 1)[-1].removesuffix(".fx")


def _effect(name: str, *shots: Shot) -> Effect:
    return Effect(f"naming/{name}.fx", shots)


ANISOTROPIC = Refusal(
    "reference",
    DISAGREE,
    "MinFilter = Anisotropic: the reference renderer filters it as trilinear, the GL path "
    "with the driver's anisotropic filter (docs/reference.md), so the texture's detail "
    "differs where the surface is seen edge-on (agreement holds with MinFilter = Linear)",
)

SUN = (0.45, 0.7, 0.55)  # towards the light, normalised enough for the lighting to read it
SUN_DOWN = (-0.45, -0.7, -0.55)  # the direction the light travels
LAMP = (2.0, 3.0, 3.0)
WHITE = (1.0, 1.0, 1.0)
WHITE4 = (1.0, 1.0, 1.0, 1.0)
_EYE = np.array(VIEWS["front"][0])
FORWARD = tuple(-_EYE / np.linalg.norm(_EYE))  # where the front view's camera looks
SAS = {
    "WorldITXf": WORLD_INVERSE_TRANSPOSE,
    "WvpXf": WORLD_VIEW_PROJECTION,
    "WorldXf": WORLD,
    "ViewIXf": VIEW_INVERSE,
}

NAMING: tuple[Preview, ...] = (
    # ---- RenderMonkey ----------------------------------------------------------------------
    Preview(
        _effect(
            "rendermonkey-textured-plastic",
            Shot(
                "Textured_Plastic",
                values={
                    "matViewProjection": VIEW_PROJECTION,
                    "vViewPosition": EYE4,
                    "vLightPosition": (*LAMP, 1.0),
                },
                textures={"base_Tex": "brick"},
            ),
        ),
        "RenderMonkey, hand-typed variables (no semantics)",
        "matViewProjection, vViewPosition and vLightPosition by name; base_Tex/baseMap a "
        "colour checker",
    ),
    Preview(
        _effect(
            "rendermonkey-vertex-wobble",
            Shot(
                "Wobble",
                values={
                    "matWorldViewProjection": WORLD_VIEW_PROJECTION,
                    "matWorldInverseTranspose": WORLD_INVERSE_TRANSPOSE,
                    "matWorld": WORLD,
                    "vViewPosition": EYE4,
                    "fTime0_X": 0.7,
                },
            ),
        ),
        "RenderMonkey, predefined variables with their semantics",
        "transforms by RenderMonkey semantics (WorldViewProjection, WorldInverseTranspose); "
        "vViewPosition : ViewPosition; fTime0_X : Time0_X",
        strict=DRAWN,
    ),
    Preview(
        _effect(
            "rendermonkey-screen-ripple",
            Shot(
                "Screen_Ripple",
                model="quad",
                values={"fTime0_X": 0.4},
                textures={"Scene_Tex": "brick"},
            ),
        ),
        "RenderMonkey, screen-aligned-quad pass",
        "the model: a full-screen quad for a pass-through vertex shader; Scene_Tex "
        "(RenderColorTarget) a placeholder",
        strict_model="quad",
    ),
    # ---- FX Composer / SAS -----------------------------------------------------------------
    Preview(
        _effect(
            "fxcomposer-lambert-pointlight",
            Shot(
                "Lambert",
                values={
                    "WorldViewProj": WORLD_VIEW_PROJECTION,
                    "WorldIT": WORLD_INVERSE_TRANSPOSE,
                    "World": WORLD,
                    "ViewInverse": VIEW_INVERSE,
                    "LightPos": LAMP,
                    "LightColor": WHITE4,
                },
            ),
        ),
        "FX Composer 1 (SAS semantics, WorldViewProj/WorldIT/ViewInverse)",
        "the lamp's position and colour from Object = PointLight0 (Space = World, "
        "UIWidget = Color); the eye from ViewInverse",
    ),
    Preview(
        _effect(
            "fxcomposer-blinn-directional",
            Shot(
                "Blinn",
                values={
                    "wvp": WORLD_VIEW_PROJECTION,
                    "worldMatrix": WORLD,
                    "normalMatrix": WORLD_INVERSE_TRANSPOSE,
                    "viewInv": VIEW_INVERSE,
                    "sunDir": SUN_DOWN,
                    "sunColor": (1.0, 0.95, 0.85),
                    "glossiness": 40.0,
                },
            ),
        ),
        "FX Composer 2, the author's own names (only semantics and annotations say what)",
        "transforms by semantic alone; the sun's direction from Object = DirectionalLight0; "
        "a colour for UIWidget = Color; a value between UIMin and UIMax",
        strict=DRAWN,
    ),
    Preview(
        _effect(
            "fxcomposer-textured-resourcename",
            Shot(
                "Main",
                values={**SAS, "Lamp0Dir": SUN_DOWN},
                textures={"ColorTexture": "brick"},
            ),
        ),
        "FX Composer 2 (Xf suffixes, ResourceName)",
        "ColorTexture (ResourceName names a file that is not there) a colour checker; "
        "Lamp0Dir from Object = DirectionalLight0",
        strict=DRAWN,
    ),
    Preview(
        _effect(
            "fxcomposer-fresnel-cube",
            Shot(
                "Fresnel",
                values=SAS,
                textures={"EnvTexture": "sky"},
            ),
        ),
        "FX Composer 2 (ResourceType = Cube)",
        "an environment cube left unset: the sky cube",
        strict=DRAWN,
    ),
    # ---- DirectX SDK -----------------------------------------------------------------------
    Preview(
        _effect(
            "dxsdk-basic-hlsl",
            *(
                Shot(
                    technique,
                    values={
                        "g_mWorld": WORLD,
                        "g_mWorldViewProjection": WORLD_VIEW_PROJECTION,
                        "g_LightDir": SUN,
                        "g_LightDiffuse": WHITE4,
                        "g_MaterialDiffuseColor": (0.9, 0.8, 0.7, 1.0),
                        "g_MaterialAmbientColor": (0.12, 0.12, 0.15, 1.0),
                        "g_fTime": 1.0,
                    },
                    textures={"g_MeshTexture": "brick"},
                )
                for technique in ("RenderSceneWithTexture", "RenderSceneNoTexture")
            ),
        ),
        "DirectX SDK (g_m*, g_Light*, g_Material*, g_MeshTexture)",
        "g_mWorldViewProjection and g_mWorld by name; the light's direction and colour and "
        "the material colours by name, with no annotation at all; g_MeshTexture a checker",
    ),
    Preview(
        _effect(
            "dxsdk-env-mapping",
            Shot(
                "RenderEnvMapped",
                values={
                    "g_mWorld": WORLD,
                    "g_mWorldViewProjection": WORLD_VIEW_PROJECTION,
                    "g_vEyePt": EYE,
                    "g_LightDir": SUN,
                },
                textures={"g_txDiffuse": "brick", "g_txEnvMap": "sky"},
            ),
        ),
        "DirectX SDK (g_vEyePt, g_txEnvMap)",
        "the eye from g_vEyePt; g_txEnvMap behind a samplerCUBE: the sky cube",
    ),
    Preview(
        _effect(
            "dxsdk-texture-shader",
            Shot(
                "RenderTiled",
                values={
                    "g_mWorld": WORLD,
                    "g_mWorldViewProjection": WORLD_VIEW_PROJECTION,
                    "g_LightDir": SUN,
                },
                textures={"g_txTiles": "brick"},
            ),
        ),
        "DirectX SDK, a D3DX texture shader",
        "g_txTiles filled by the texture shader its annotations name (string function = "
        '"GenerateTiles", 128x128)',
    ),
    Preview(
        _effect(
            "dxsdk-point-sprites",
            Shot(
                "RenderSparks",
                model="point-particles",
                values={"g_mWorldViewProj": VIEW_PROJECTION, "g_fTime": 0.6},
                textures={"g_txSpark": "sprite"},
            ),
        ),
        "DirectX SDK, point sprites",
        "the model: the particle cloud for a PSIZE writer; g_mWorldViewProj by name",
        strict_model="particles",
    ),
    # ---- XNA tutorial series (x-prefixed constants) -----------------------------------------
    Preview(
        _effect(
            "xna-tutorial-planet",
            Shot(
                "Planet",
                values={
                    "xWorld": WORLD,
                    "xView": VIEW,
                    "xProjection": PROJECTION,
                    "xLightDirection": SUN_DOWN,
                    "xCamPos": EYE,
                    "xAmbient": 0.1,
                    "xEnableLighting": True,
                },
                textures={"xTexture": "brick"},
            ),
        ),
        "XNA tutorial series (xWorld, xView, xProjection, xLightDirection, xTexture)",
        "xWorld, xView, xProjection, xCamPos and xLightDirection by name; xAmbient and the "
        "xEnableLighting switch unset; xTexture a checker",
    ),
    Preview(
        _effect(
            "xna-tutorial-lightmap",
            Shot(
                "LightMapped",
                model="lightmapped-sphere",
                values={"xWorldViewProjection": WORLD_VIEW_PROJECTION},
                textures={"xTexture": "brick", "xLightMap": "canyon-height"},
            ),
        ),
        "XNA tutorial series (xWorldViewProjection)",
        "a second UV set (TEXCOORD1) the sphere lacks; xLightMap, a role the names do not "
        "say, a placeholder",
        strict=REFUSED,
        missing="TEXCOORD1",
    ),
    Preview(
        _effect(
            "xna-tutorial-point-light",
            Shot(
                "Lamp",
                values={
                    "xWorldViewProjection": WORLD_VIEW_PROJECTION,
                    "xWorld": WORLD,
                    "xLightPos": LAMP,
                    "xLightPower": 1.2,
                    "xAmbient": 0.15,
                },
                textures={"xTexture": "brick"},
            ),
        ),
        "XNA tutorial series (xLightPos, xLightPower)",
        "xWorldViewProjection by name; the lamp's position xLightPos and a power for xLightPower",
    ),
    # ---- MonoGame --------------------------------------------------------------------------
    Preview(
        _effect(
            "monogame-textured-template",
            Shot(
                "BasicColorDrawing",
                values={"WorldViewProjection": WORLD_VIEW_PROJECTION},
                textures={"Texture": "brick"},
            ),
        ),
        "MonoGame effect template (WorldViewProjection, Texture)",
        "WorldViewProjection by XNA's name; a Texture2D named Texture: a colour checker",
    ),
    Preview(
        _effect(
            "monogame-sprite-sepia",
            Shot("SpriteDrawing", model="quad", textures={"SpriteTexture": "brick"}),
        ),
        "MonoGame sprite effect (pixel shader only)",
        "the model: a full-screen quad for a pass with no vertex shader; SpriteTexture a "
        "placeholder",
        strict_model="quad",
    ),
    Preview(
        _effect(
            "monogame-diffuse-specular",
            Shot(
                "Specular",
                values={
                    "World": WORLD,
                    "View": VIEW,
                    "Projection": PROJECTION,
                    "WorldInverseTranspose": WORLD_INVERSE_TRANSPOSE,
                    "LightDirection": SUN_DOWN,
                    "ViewVector": FORWARD,
                },
                textures={"ModelTexture": "brick"},
            ),
        ),
        "MonoGame 3D tutorial (World, View, Projection, WorldInverseTranspose)",
        "LightDirection and ViewVector (the camera's forward direction) by name; "
        "ModelTexture a checker",
    ),
    Preview(
        _effect(
            "xna-post-register-sampler",
            Shot("Warm", model="quad", textures={"TextureSampler": "brick"}),
        ),
        "XNA 3.1 post-process (sampler by register s0 only)",
        "the model: a full-screen quad for a pixel-shader-only pass; a texture for a sampler "
        "with no texture parameter",
        strict_model="quad",
        strict=DRAWN,
    ),
    # ---- GLSL ports and course frameworks --------------------------------------------------
    Preview(
        _effect(
            "glsl-port-phong",
            Shot(
                "Phong",
                values={
                    "model": WORLD,
                    "view": VIEW,
                    "projection": PROJECTION,
                    "lightPos": LAMP,
                    "viewPos": EYE,
                    "lightColor": WHITE,
                    "objectColor": (1.0, 0.5, 0.31),
                },
            ),
        ),
        "GLSL port (model, view, projection, lightPos, viewPos)",
        "the lower-case model/view/projection matrices; lightPos, viewPos, lightColor and "
        "objectColor by name",
    ),
    Preview(
        _effect(
            "glsl-port-camel-uniforms",
            Shot(
                "Toon",
                values={
                    "uModelViewProjection": WORLD_VIEW_PROJECTION,
                    "uModelMatrix": WORLD,
                    "uNormalMatrix": NORMAL_MATRIX,
                    "uLightDirection": SUN_DOWN,
                    "uCameraPosition": EYE,
                },
            ),
        ),
        "course framework, u-prefixed camel case (uModelViewProjection, uNormalMatrix)",
        "uModelViewProjection and uModelMatrix; uNormalMatrix, a float3x3; uLightDirection "
        "and uCameraPosition",
    ),
    Preview(
        _effect(
            "glsl-port-normal-map",
            Shot(
                "NormalMapped",
                values={
                    "u_mvpMatrix": WORLD_VIEW_PROJECTION,
                    "u_modelMatrix": WORLD,
                    "u_lightPos": LAMP,
                    "u_eyePos": EYE,
                },
                textures={"u_diffuseMap": "brick", "u_normalMap": "brick-normal"},
            ),
        ),
        "GLSL port, u_ snake case (u_mvpMatrix, u_lightPos)",
        "u_normalMap unset: a bumpy normal map; u_diffuseMap a checker; u_lightPos and u_eyePos",
    ),
    Preview(
        _effect(
            "glsl-port-instancing",
            Shot(
                "Instanced",
                model="instanced-sphere",
                values={"view": VIEW, "projection": PROJECTION, "lightDir": SUN_DOWN},
                textures={"texture_diffuse1": "brick"},
            ),
        ),
        "GLSL port, instancing (aInstanceMatrix, texture_diffuse1)",
        "one identity instance for the float4x4 aInstanceMatrix : TEXCOORD1; "
        "texture_diffuse1 a checker",
        strict=REFUSED,
        missing="TEXCOORD1",
    ),
    # ---- a DirectX 9 textbook (uniform extern gXxx) ----------------------------------------
    Preview(
        _effect(
            "book-phong-directional",
            Shot(
                "PhongTech",
                values={
                    "gWorld": WORLD,
                    "gWorldInvTrans": WORLD_INVERSE_TRANSPOSE,
                    "gWVP": WORLD_VIEW_PROJECTION,
                    "gEyePosW": EYE,
                    "gLightVecW": SUN_DOWN,
                    "gAmbientMtrl": (0.9, 0.85, 0.8, 1.0),
                    "gAmbientLight": (0.2, 0.2, 0.2, 1.0),
                    "gDiffuseMtrl": (0.9, 0.85, 0.8, 1.0),
                    "gDiffuseLight": WHITE4,
                    "gSpecularMtrl": (0.6, 0.6, 0.6, 1.0),
                    "gSpecularLight": WHITE4,
                    "gSpecularPower": 16.0,
                },
                textures={"gTex": "brick"},
                refusal=ANISOTROPIC,
            ),
        ),
        "DirectX 9 textbook (uniform extern gWVP, gWorldInvTrans, gEyePosW, gXxxMtrl)",
        "gWVP, gWorld, gWorldInvTrans and gEyePosW; gLightVecW; six material and light "
        "colours and gSpecularPower by name alone",
    ),
    Preview(
        _effect(
            "book-height-displacement",
            Shot(
                "DisplacementTech",
                values={"gWorld": WORLD, "gWVP": WORLD_VIEW_PROJECTION, "gLightVecW": SUN_DOWN},
                textures={"gHeightMap": "canyon-height"},
            ),
        ),
        "DirectX 9 textbook, displacement (gHeightMap read by the vertex shader)",
        "gHeightMap unset: a height map, sampled in the vertex shader",
    ),
    Preview(
        _effect(
            "book-vertex-blend",
            Shot(
                "VBlend2Tech",
                model="skinned-sphere",
                values={
                    "gWorld": WORLD,
                    "gWVP": WORLD_VIEW_PROJECTION,
                    "gFinalXForms": IDENTITY_PALETTE,
                    "gLightVecW": SUN_DOWN,
                },
                textures={"gTex": "brick"},
            ),
        ),
        "DirectX 9 textbook, vertex blending (gFinalXForms)",
        "skinning in bind pose: BLENDWEIGHT0 and BLENDINDICES0 the sphere lacks, and an "
        "identity palette for gFinalXForms",
        strict=REFUSED,
        missing="BLENDWEIGHT0",
    ),
    # ---- an old tutorial series (matXxx, vecXxx) -------------------------------------------
    Preview(
        _effect(
            "tutorial-diffuse-specular",
            Shot(
                "Metal",
                values={
                    "matWorldViewProj": WORLD_VIEW_PROJECTION,
                    "matWorld": WORLD,
                    "vecLightDir": (*SUN, 0.0),
                    "vecEye": EYE4,
                },
            ),
        ),
        "shader tutorial series (matWorldViewProj, vecLightDir, vecEye)",
        "matWorldViewProj and matWorld; vecLightDir and vecEye as float4s",
    ),
    # ---- NVIDIA shader library -------------------------------------------------------------
    Preview(
        _effect(
            "nvidia-plastic",
            Shot("Main", values={**SAS, "Lamp0Pos": LAMP, "Lamp0Color": WHITE}),
        ),
        "NVIDIA shader library (WorldXf, ViewIXf, WvpXf, Lamp0Pos)",
        "Lamp0Pos from Object = PointLight0 and Lamp0Color (Object = Pointlight0, another "
        "letter case) from the same light",
    ),
    Preview(
        _effect(
            "nvidia-bump-reflect",
            Shot(
                "Main",
                values={**SAS, "Lamp0Dir": SUN_DOWN},
                textures={"NormalTexture": "brick-normal", "EnvTexture": "sky"},
            ),
        ),
        "NVIDIA shader library, bump and reflection",
        "NormalTexture unset: a bumpy normal map; EnvTexture (ResourceType = Cube): the sky "
        "cube; tangent frames for TANGENT0 and BINORMAL0",
    ),
    Preview(
        _effect(
            "nvidia-stripe-texture",
            Shot(
                "Main",
                values={
                    "WorldITXf": WORLD_INVERSE_TRANSPOSE,
                    "WvpXf": WORLD_VIEW_PROJECTION,
                    "Lamp0Dir": SUN_DOWN,
                },
                textures={"StripeTex": "stripes"},
            ),
        ),
        "NVIDIA shader library, a procedural texture",
        'StripeTex filled by its texture shader (string function = "make_stripe_tex", 128x1)',
    ),
    Preview(
        _effect(
            "nvidia-post-scanlines",
            Shot(
                "Main",
                model="quad",
                values={"ViewportPixelSize": (128.0, 128.0)},
                textures={"SceneTexture": "brick"},
            ),
        ),
        "NVIDIA shader library, post-processing (VIEWPORTPIXELSIZE, RENDERCOLORTARGET)",
        "the model: a full-screen quad for a screen-quad vertex shader; ViewportPixelSize "
        "by its SAS semantic; SceneTexture a placeholder",
        strict_model="quad",
    ),
    # ---- skinning and instancing in XNA's own style ----------------------------------------
    Preview(
        _effect(
            "xna-skinned-bones",
            Shot(
                "SkinnedModelTechnique",
                model="skinned-sphere",
                values={
                    "Bones": IDENTITY_PALETTE,
                    "View": VIEW,
                    "Projection": PROJECTION,
                    "CameraPosition": EYE,
                    "Light1Direction": SUN_DOWN,
                    "Light2Direction": (0.8, 0.0, -0.6),
                },
                textures={"Texture": "brick"},
            ),
        ),
        "XNA SkinnedModel sample (Bones, View, Projection)",
        "skinning in bind pose: BLENDINDICES0 and BLENDWEIGHT0 the sphere lacks, and "
        "identity Bones; two light directions (Light1Direction, Light2Direction)",
        strict=REFUSED,
        missing="BLENDINDICES0",
    ),
    Preview(
        _effect(
            "xna-instanced-blendweight",
            Shot(
                "HardwareInstancing",
                model="instanced-sphere-blendweight",
                values={"View": VIEW, "Projection": PROJECTION, "LightDirection": SUN_DOWN},
                textures={"Texture": "brick"},
            ),
        ),
        "XNA 4.0 hardware instancing (float4x4 instanceTransform : BLENDWEIGHT)",
        "one identity instance for a float4x4 input on BLENDWEIGHT (not skinning weights); "
        "LightDirection",
        strict=REFUSED,
        missing="BLENDWEIGHT0",
    ),
    # ---- Direct3D 10 tutorials -------------------------------------------------------------
    Preview(
        _effect(
            "d3d10-tutorial-textured",
            Shot(
                "Render",
                values={
                    "mWorldViewProjection": WORLD_VIEW_PROJECTION,
                    "mWorld": WORLD,
                    "vLightDir": (*SUN, 0.0),
                    "vLightColor": WHITE4,
                },
                textures={"txDiffuse": "brick"},
            ),
        ),
        "Direct3D 10 tutorials (cbuffers, mWorldViewProjection, txDiffuse, technique10)",
        "mWorldViewProjection and mWorld inside cbuffers; vLightDir and vLightColor; a "
        "Texture2D read by Sample: a checker",
    ),
)
