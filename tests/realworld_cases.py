"""The real-world corpus's table: for every effect under `tests/corpus/realworld/`, what a
course would draw with it (one `Shot` per technique: model, textures, parameter values) and
how far fxcompat gets today (`Refusal`s; see `tests/realworld.py`). The naming corpus's rows
(`naming/`, effects that leave every transform, light and texture unset, for the preview rig)
are in `tests/realworld_naming.py` and join the table at its end.

Values are what a game would set: the shared camera (`realworld.transforms`) by role, colours
and strengths in the ranges the effects' own defaults use. Post-processing effects are drawn
on the full-screen quad with the brick texture as the scene.
"""

from __future__ import annotations

from tests.realworld import (
    DISAGREE,
    EYE,
    EYE4,
    IDENTITY_PALETTE,
    LIGHT_VIEW_PROJECTION,
    PROJECTION,
    SKY_INVERSE,
    VIEW,
    VIEW_INVERSE,
    VIEW_PROJECTION,
    VIEW_PROJECTION_T,
    WORLD,
    WORLD_INVERSE_TRANSPOSE,
    WORLD_VIEW_PROJECTION,
    Effect,
    Refusal,
    Shot,
)
from tests.realworld_naming import NAMING

XNA = {"World": WORLD, "View": VIEW, "Projection": PROJECTION}
LAB = {**XNA, "CameraPosition": EYE}
# A 15-tap horizontal blur a texel of the 64-texel-wide target apart, weights 1/(1+|d|).
BLUR_OFFSETS = [(d / 64.0, 0.0) for d in range(-7, 8)]
_TAPS = [1 / (1 + abs(d)) for d in range(-7, 8)]
BLUR_WEIGHTS = [w / sum(_TAPS) for w in _TAPS]
SAS = {"WorldITXf": WORLD_INVERSE_TRANSPOSE, "WvpXf": WORLD_VIEW_PROJECTION}

# ---- what fxcompat refuses today, by form ---------------------------------------------------
# Each message is the first error, exactly. Where patching the form away (in a scratch copy)
# showed what the effect meets next, the comment says so.

SYNTAX = "syntax error: unexpected "
DEPENDENT_READS = Refusal(
    "reference",
    DISAGREE,
    "texture reads at a UV offset by another texture's value (parallax): the 8-bit filtering "
    "and level of detail of the two renderers differ at the bricks' sharp edges (agreement "
    "holds with the offset scaled to 0)",
)


EFFECTS: tuple[Effect, ...] = (
    # ---- course labs, sharing ..\Common headers --------------------------------------------
    Effect("xna-lab/Effects/diffuse-per-vertex.fx", (Shot("Diffuse", values=XNA),)),
    Effect("xna-lab/Effects/phong-per-pixel.fx", (Shot("Phong", values=LAB),)),
    Effect(
        "xna-lab/Effects/textured-phong.fx",
        (Shot("Textured", values=LAB, textures={"ModelTexture": "brick"}),),
    ),
    Effect(
        "xna-lab/Effects/normal-mapping.fx",
        (
            Shot(
                "NormalMapping",
                values=LAB,
                textures={"ColorMap": "brick", "NormalMap": "brick-normal"},
            ),
        ),
    ),
    Effect(
        "xna-lab/Effects/parallax-mapping.fx",
        (
            Shot(
                "Parallax",
                values=LAB,
                textures={
                    "DiffuseTexture": "brick",
                    "NormalTexture": "brick-normal",
                    "HeightTexture": "brick-height",
                },
                refusal=DEPENDENT_READS,
            ),
        ),
    ),
    Effect(
        "xna-lab/Effects/environment-map.fx",
        (
            Shot(
                "Reflection", values={**XNA, "EyePosition": EYE}, textures={"EnvironmentMap": "sky"}
            ),
        ),
    ),
    Effect("xna-lab/Effects/toon-outline.fx", (Shot("Toon", model="torus", values=XNA),)),
    Effect(
        "xna-lab/Effects/point-lights.fx",
        (
            Shot(
                "PointLights",
                values={
                    **XNA,
                    "LightPositions": [(1.5, 1, 1.5), (-1.5, 0.5, 1), (0, -1.5, 1.5), (0, 0, 0)],
                    "LightColors": [(1, 0.3, 0.2), (0.2, 0.5, 1), (0.3, 1, 0.3), (0, 0, 0)],
                    "LightRanges": [4, 4, 4, 1],
                },
            ),
        ),
    ),
    Effect(
        "xna-lab/Effects/fog.fx",
        (
            Shot("LinearFog", model="torus", values={**XNA, "FogStart": 2.5, "FogEnd": 4}),
            Shot("ExponentialFog", model="torus", values=XNA),
        ),
    ),
    Effect(
        "xna-lab/Effects/shadow-map.fx",
        (
            Shot("DepthFromLight", values={**XNA, "LightViewProjection": LIGHT_VIEW_PROJECTION}),
            Shot(
                "LitWithShadows",
                values={**XNA, "LightViewProjection": LIGHT_VIEW_PROJECTION},
                textures={"Diffuse": "brick", "ShadowDepth": "shadow-disc"},
            ),
        ),
    ),
    Effect(
        "xna-lab/Effects/terrain-multitexture.fx",
        (
            Shot(
                "MultiTextured",
                model="layered-grid",
                view="above",
                values=XNA,
                textures={
                    "xSand": "brick",
                    "xGrass": "brick-normal",
                    "xRock": "brick-height",
                    "xSnow": "reflective",
                },
            ),
        ),
    ),
    Effect(
        "xna-lab/Effects/gouraud-vs11.fx",
        (
            Shot(
                "Gouraud",
                values={"WorldViewProj": WORLD_VIEW_PROJECTION, "World": WORLD},
                textures={"DiffuseMap": "brick"},
            ),
        ),
    ),
    # ---- XNA Creators Club samples ---------------------------------------------------------
    Effect(
        "creators-club/Bloom/bloom-extract.fx",
        (
            Shot(
                "BloomExtract",
                model="quad",
                textures={"SceneSampler": "brick"},
            ),
        ),
    ),
    Effect(
        "creators-club/Bloom/gaussian-blur.fx",
        (
            Shot(
                "GaussianBlur",
                model="quad",
                textures={"SourceSampler": "brick"},
                values={"TapOffsets": BLUR_OFFSETS, "TapWeights": BLUR_WEIGHTS},
            ),
        ),
    ),
    Effect(
        "creators-club/Bloom/bloom-combine.fx",
        (
            Shot(
                "BloomCombine",
                model="quad",
                textures={"GlowSampler": "brick-height", "OriginalScene": "brick"},
            ),
        ),
    ),
    Effect(
        "creators-club/NonPhotoRealistic/cartoon.fx",
        (
            Shot("Toon", values=XNA, textures={"Texture": "brick"}),
            Shot("NormalDepth", model="torus", values=XNA),
        ),
    ),
    Effect(
        "creators-club/NonPhotoRealistic/edge-detect.fx",
        (
            Shot(
                "EdgeDetect",
                model="quad",
                textures={"SceneSampler": "brick", "NormalDepthTexture": "brick-normal"},
            ),
        ),
    ),
    Effect(
        "creators-club/skinned-model.fx",
        (
            Shot(
                "SkinnedModelTechnique",
                model="skinned-sphere",
                values={"Bones": IDENTITY_PALETTE, "View": VIEW, "Projection": PROJECTION},
                textures={"Texture": "brick"},
            ),
        ),
    ),
    Effect(
        "creators-club/skinned-effect-shader-index.fx",
        (
            Shot(
                "SkinnedEffect",
                values={
                    "BoneTransforms": IDENTITY_PALETTE,
                    "WorldViewProj": WORLD_VIEW_PROJECTION,
                    "World": WORLD,
                    "EyePosition": EYE,
                    "ShaderIndex": 4,
                },
                model="skinned-sphere",
                textures={"Texture": "brick"},
            ),
        ),
    ),
    Effect(
        "creators-club/instanced-model.fx",
        (
            Shot(
                "HardwareInstancing",
                model="instanced-cube",
                view="close",
                values=XNA,
                textures={"Texture": "brick"},
            ),
            Shot(
                "NoInstancing",
                model="cube",
                view="close",
                values=XNA,
                textures={"Texture": "brick"},
            ),
        ),
    ),
    Effect(
        "creators-club/particle-point-sprites.fx",
        (
            Shot(
                "Particles",
                model="point-particles",
                values={
                    "View": VIEW,
                    "Projection": PROJECTION,
                    "CurrentTime": 1.0,
                    "ViewportHeight": 64.0,
                },
                textures={"Texture": "sprite"},
            ),
        ),
    ),
    Effect(
        "creators-club/particle-billboards.fx",
        (
            Shot(
                "Particles",
                model="corner-particles",
                values={"View": VIEW, "Projection": PROJECTION, "CurrentTime": 1.5},
                textures={"Texture": "sprite"},
            ),
        ),
    ),
    # ---- MonoGame templates ----------------------------------------------------------------
    Effect(
        "monogame/lit-vertex-color.fx",
        (
            Shot(
                "BasicColorDrawing",
                model="coloured-sphere",
                values={"WorldViewProjection": WORLD_VIEW_PROJECTION, "World": WORLD},
            ),
        ),
    ),
    Effect(
        "monogame/sprite-grayscale.fx",
        (
            Shot(
                "SpriteDrawing",
                model="coloured-quad",
                textures={"SpriteTexture": "brick"},
                values={"Amount": 0.7},
            ),
        ),
    ),
    Effect(
        "monogame/texture2d-sample.fx",
        (
            Shot(
                "Textured",
                values={"World": WORLD, "ViewProjection": VIEW_PROJECTION},
                textures={"DiffuseTexture": "brick"},
            ),
        ),
    ),
    Effect(
        "monogame/light-2d.fx",
        (
            Shot(
                "SpriteDrawing",
                model="quad",
                textures={"SpriteTexture": "brick"},
                values={
                    "LightPositions": [(0.3, 0.3), (0.7, 0.4), (0.5, 0.8)],
                    "LightColors": [(1, 0.6, 0.3), (0.3, 0.6, 1), (0.6, 1, 0.4)],
                },
            ),
        ),
    ),
    Effect(
        "monogame/alpha-cutout.fx",
        (
            Shot(
                "Cutout",
                values={
                    "WorldViewProjection": WORLD_VIEW_PROJECTION,
                    "World": WORLD,
                    "Cutoff": 0.3,
                },
                textures={"Texture": "sprite"},
            ),
        ),
    ),
    # ---- FX Composer / SAS -----------------------------------------------------------------
    Effect(
        "fx-composer/blinn-textured.fx",
        (
            Shot(
                "Textured",
                values={**SAS, "WorldXf": WORLD, "ViewIXf": VIEW_INVERSE},
                textures={"ColorTexture": "brick"},
            ),
            Shot("Untextured", values={**SAS, "WorldXf": WORLD, "ViewIXf": VIEW_INVERSE}),
        ),
    ),
    Effect(
        "fx-composer/checker-procedural.fx",
        (Shot("Checker", values=SAS),),
    ),
    Effect(
        "fx-composer/gooch-dx10.fx",
        (
            Shot(
                "Gooch10", values={**SAS, "WorldXf": WORLD}, textures={"ToneTexture": "reflective"}
            ),
        ),
    ),
    Effect(
        "fx-composer/post-glow.fx",
        (
            Shot(
                "Glow",
                model="quad",
                values={"ViewportPixelSize": (64.0, 64.0)},
                textures={
                    "SceneTexture": "brick",
                    "GlowHTexture": "brick-height",
                    "GlowVTexture": "brick-height",
                },
            ),
        ),
    ),
    # ---- RenderMonkey ----------------------------------------------------------------------
    Effect(
        "rendermonkey/textured-rim-light.fx",
        (
            Shot(
                "Rim_Lit",
                values={
                    "matWorld": WORLD,
                    "matViewProjection": VIEW_PROJECTION,
                    "vViewPosition": EYE4,
                },
                textures={"base_Tex": "brick"},
            ),
        ),
    ),
    Effect(
        "rendermonkey/glass-two-pass.fx",
        (
            Shot(
                "Glass",
                model="torus",
                values={
                    "matWorld": WORLD,
                    "matViewProjection": VIEW_PROJECTION,
                    "vViewPosition": EYE4,
                },
                textures={"Environment_Tex": "sky"},
            ),
        ),
    ),
    Effect(
        "rendermonkey/wood-procedural.fx",
        (
            Shot(
                "Wood",
                model="torus",
                values={"view_proj_matrix": VIEW_PROJECTION_T},
                textures={"Noise_Tex": "noise"},
            ),
        ),
    ),
    Effect(
        "rendermonkey/ocean-waves.fx",
        (
            Shot(
                "Ocean",
                model="grid",
                view="above",
                values={
                    "matViewProjection": VIEW_PROJECTION,
                    "vViewPosition": EYE4,
                    "fTime0_X": 2.0,
                },
            ),
        ),
    ),
    # ---- DirectX SDK samples ---------------------------------------------------------------
    Effect(
        "dxsdk/lights-per-technique.fx",
        (
            *(
                Shot(
                    technique,
                    values={
                        "g_mWorld": WORLD,
                        "g_mWorldViewProj": WORLD_VIEW_PROJECTION,
                        "g_vLightDir": [(0.6, 0.6, 0.5), (-0.7, 0.2, 0.6), (0, -0.8, 0.6)],
                        "g_vLightColor": [(1, 0.8, 0.6), (0.3, 0.4, 0.9), (0.4, 0.8, 0.4)],
                    },
                    textures={"g_txMesh": "brick"},
                )
                for technique in (
                    "RenderScene_Hemi_1Light_Textured",
                    "RenderScene_Hemi_3Lights_Textured",
                    "RenderScene_2Lights_Untextured",
                )
            ),
        ),
    ),
    Effect(
        "dxsdk/hdr-tone-map.fx",
        (
            Shot(
                "ToneMap",
                model="quad",
                textures={"s0": "brick", "s1": "brick-height"},
            ),
        ),
    ),
    Effect(
        "dxsdk/parallax-occlusion.fx",
        tuple(
            Shot(
                technique,
                values={
                    "g_mWorld": WORLD,
                    "g_mWorldViewProjection": WORLD_VIEW_PROJECTION,
                    "g_vEye": EYE4,
                },
                textures={"g_txAlbedo": "brick", "g_txNormalHeight": "normal-height"},
                refusal=DEPENDENT_READS,
            )
            for technique in ("ParallaxOcclusion", "ParallaxOcclusionNoShadow")
        ),
    ),
    Effect(
        "dxsdk/vertex-texture-terrain.fx",
        (
            Shot(
                "VertexTextureTerrain",
                model="grid",
                view="above",
                values={"g_mWorldViewProjection": WORLD_VIEW_PROJECTION},
                textures={"g_txHeight": "canyon-height"},
            ),
        ),
    ),
    Effect(
        "dxsdk/gbuffer-mrt.fx",
        (
            Shot(
                "GBuffer",
                values={"g_mWorld": WORLD, "g_mView": VIEW, "g_mProj": PROJECTION},
                textures={"g_txAlbedo": "brick"},
            ),
        ),
    ),
    Effect(
        "dxsdk/skybox.fx",
        (
            Shot(
                "Skybox",
                model="quad",
                values={"g_mInvViewProj": SKY_INVERSE},
                textures={"g_EnvironmentTexture": "sky"},
            ),
        ),
    ),
    Effect(
        "dxsdk/indexed-skinning.fx",
        (
            Shot(
                "PaletteSkinning",
                model="skinned-sphere-d3dcolor",
                values={"g_mPalette": IDENTITY_PALETTE, "g_mViewProj": VIEW_PROJECTION},
            ),
        ),
    ),
    # ---- tutorials and old course packs ----------------------------------------------------
    Effect(
        "tutorial/series-effects.fx",
        (
            Shot("Pretransformed", model="coloured-quad"),
            Shot(
                "Colored",
                model="coloured-sphere",
                values={"xWorld": WORLD, "xView": VIEW, "xProjection": PROJECTION},
            ),
            Shot(
                "Textured",
                values={"xWorld": WORLD, "xView": VIEW, "xProjection": PROJECTION},
                textures={"xTexture": "brick"},
            ),
            Shot(
                "Billboards",
                model="billboards",
                values={"xWorld": WORLD, "xView": VIEW, "xProjection": PROJECTION, "xCamPos": EYE},
                textures={"xTexture": "sprite"},
            ),
        ),
    ),
    Effect(
        "tutorial/old-compiler-quirks.fx",
        (
            Shot(
                "striped",
                values={"matWVP": WORLD_VIEW_PROJECTION, "matWorld": WORLD},
                textures={"AlbedoTex": "brick"},
            ),
        ),
    ),
    Effect(
        "tutorial/screen-door-vpos.fx",
        (
            Shot(
                "ScreenDoor", values={"WorldViewProjection": WORLD_VIEW_PROJECTION, "World": WORLD}
            ),
        ),
    ),
    # ---- the naming corpus (tests/realworld_naming.py) -------------------------------------
    *(preview.effect for preview in NAMING),
)
