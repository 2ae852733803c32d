"""Runtime benchmark: `EffectPass.apply()` + `draw()` against raw moderngl for the same draws,
and the render command's own costs: a render against its size and mesh, and PNG encoding.

Both sides draw the lecture's NormalMap.fx on a sphere (the demo's `y_up(uv_sphere())`) with
its brick textures, on one GL context into one render target, with the World matrix changed
before every draw so each side uploads a matrix each time. The raw side is what a hand-written
moderngl program does with the GLSL program the effect compiled: a vertex array over buffers
holding the same vertex channels in the same layout (the effect's own buffers are private to
its pass), then per draw every uniform written with the values the effect uploads, both
textures and samplers bound, `vao.render()`. The fxcompat side sets World, calls `apply()` and
`draw(mesh)`; `apply()` writes only the uniforms whose parameters were set since the program
last drew (here World), as a program keeps its uniforms. Draws run in rounds that alternate
which side goes first; each round's batch ends with `ctx.finish()` before the clock stops. One
draw from each side is read back and compared, so both draw the same pixels.

A small target leaves the per-draw CPU work (Python, moderngl, the driver's vertex stage);
a large one adds the rasterization a real frame pays. Prints a markdown table with the ratio
measured in this run; `--profile` adds a cProfile breakdown of the fxcompat side's draws.

`--scaling` prints `render_scaling`: the CPU time of one in-process render of NormalMap (the
target made, cleared, drawn, read back) against the target's size and the sphere's triangles.
`--png` prints `png_levels`: Pillow's PNG encoding of real renders at every zlib level (and
`optimize`), the time and the file size, which is how `fxcompat render`'s default
`--png-compression` was chosen.

Run with `make bench`.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import pstats
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import moderngl
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fxcompat import load_effect  # noqa: E402
from fxcompat.content import build_vertex_channels, load_texture, uv_sphere, y_up  # noqa: E402
from fxcompat.runtime import (  # noqa: E402
    RenderTarget,
    render_effect,
    renderer_name,
    shared_context,
    upload_texture,
    xna,
)

EFFECT = ROOT / "effects" / "NormalMap.fx"
TEXTURES = {"ColorMap": "brick_color.png", "NormalMap": "brick_normal.png"}
# (target size, sphere segments and rings): the demo's sphere on a small target (per-draw CPU
# work, which on llvmpipe includes the driver's vertex stage) and on a large one (a realistic
# frame), and a coarse sphere on the small target, where little but the runtime's own work and
# moderngl's calls remain.
CASES = (((64, 64), (64, 32)), ((512, 512), (64, 32)), ((64, 64), (16, 8)))
ROUNDS = 40
DRAWS_PER_ROUND = 50  # per side: 2,000 draws of each side per target
GOAL = 1.1  # the project's goal for fxcompat / raw
GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR = 0x2601, 0x2703


class Scene:
    """The effect with textures and camera set, the mesh, and per-draw World matrices."""

    def __init__(self, ctx: Any, size: tuple[int, int], sphere: tuple[int, int]):
        self.ctx = ctx
        self.effect = load_effect(EFFECT, ctx=ctx)
        self.effect_pass = self.effect.current_technique.passes[0]
        self.mesh = y_up(uv_sphere(*sphere))
        self.textures = {
            name: load_texture(ROOT / "textures" / file) for name, file in TEXTURES.items()
        }
        for name, data in self.textures.items():
            self.effect.parameters[name].set_value(data)
        eye = (0.0, 0.0, 3.0)
        view = xna.create_look_at(eye, (0, 0, 0), (0, 1, 0))
        aspect = size[0] / size[1]
        projection = xna.create_perspective_field_of_view(np.pi / 4, aspect, 0.1, 100.0)
        self.effect.parameters["View"].set_value(view)
        self.effect.parameters["Projection"].set_value(projection)
        self.effect.parameters["EyePosition"].set_value(eye)
        # A turn about y per draw, cycled: the same sequence for both sides.
        angles = np.linspace(0.0, 2.0 * np.pi, DRAWS_PER_ROUND, endpoint=False)
        self.worlds = [xna.create_rotation_y(a) for a in angles]


class RawDraw:
    """Hand-written moderngl for the effect's program: own buffers, textures and samplers."""

    def __init__(self, scene: Scene):
        ctx, effect_pass = scene.ctx, scene.effect_pass
        self.ctx = ctx
        self.program = effect_pass.program
        # Set once, as a program does at start-up: the states the pass asks for (XNA's defaults,
        # counter-clockwise culling being GL's back faces after the y flip).
        ctx.enable_only(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        ctx.front_face, ctx.cull_face, ctx.depth_func = "ccw", "back", "<="
        attributes = effect_pass.glsl.interface.attributes
        channels = build_vertex_channels(scene.mesh, [a.semantic for a in attributes])
        content = []
        for attribute in attributes:
            data = channels[attribute.semantic]
            content.append((ctx.buffer(data.tobytes()), f"{data.shape[1]}f", attribute.name))
        indices = ctx.buffer(scene.mesh.faces.astype("u4").tobytes())
        self.vao = ctx.vertex_array(self.program, content, indices, index_element_size=4)
        # The uniforms other than World never change here; a program keeps them as bytes.
        self.constants = [
            (u.glsl_name, f4_bytes(scene.effect.parameters[u.name].value))
            for u in effect_pass.glsl.interface.uniforms
            if u.name != "World"
        ]
        self.units = []
        for binding in effect_pass.glsl.interface.samplers:
            assert binding.texture is not None
            texture = upload_texture(ctx, scene.textures[binding.texture])
            sampler = ctx.sampler(filter=(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR))
            self.program[binding.glsl_name].value = binding.unit
            self.units.append((binding.unit, texture, sampler))

    def draw(self, world: np.ndarray) -> None:
        program = self.program
        program["World"].write(f4_bytes(world))
        for name, data in self.constants:
            program[name].write(data)
        for unit, texture, sampler in self.units:
            texture.use(location=unit)
            sampler.use(location=unit)
        self.vao.render()


def f4_bytes(value: Any) -> bytes:
    return np.asarray(value, dtype="f4").tobytes()


def fxcompat_draw(scene: Scene) -> Callable[[np.ndarray], None]:
    world_parameter = scene.effect.parameters["World"]
    effect_pass, mesh = scene.effect_pass, scene.mesh

    def draw(world: np.ndarray) -> None:
        world_parameter.set_value(world)
        effect_pass.apply()
        effect_pass.draw(mesh)

    return draw


def batch_seconds(ctx: Any, target: RenderTarget, draw: Callable[[np.ndarray], None],
                  worlds: list[np.ndarray]) -> float:  # fmt: skip
    """Seconds per draw of one batch, the GL work finished before the clock stops."""
    target.clear((0.0, 0.0, 0.0, 0.0))
    ctx.finish()
    start = time.perf_counter()
    for world in worlds:
        draw(world)
    ctx.finish()
    return (time.perf_counter() - start) / len(worlds)


def one_frame(ctx: Any, target: RenderTarget, draw: Callable[[np.ndarray], None],
              world: np.ndarray) -> np.ndarray:  # fmt: skip
    target.clear((0.0, 0.0, 0.0, 0.0))
    draw(world)
    return target.read()


def measure(ctx: Any, size: tuple[int, int], sphere: tuple[int, int]) -> dict[str, Any]:
    """Median per-draw seconds of each side on a `size` target and the pixel check."""
    scene = Scene(ctx, size, sphere)
    target = RenderTarget(ctx, size)
    try:
        ctx.viewport = (0, 0, *size)
        ours = fxcompat_draw(scene)
        raw = RawDraw(scene)
        # Raw first, on the GL state it set itself; the effect's first apply/draw then makes
        # its textures, samplers and vertex array.
        raw_image = one_frame(ctx, target, raw.draw, scene.worlds[1])
        ours_image = one_frame(ctx, target, ours, scene.worlds[1])
        difference = int(np.abs(ours_image.astype(int) - raw_image.astype(int)).max())
        covered = int((ours_image[..., 3] > 0).sum())
        sides = {"raw": raw.draw, "fxcompat": ours}
        times: dict[str, list[float]] = {name: [] for name in sides}
        for round_index in range(ROUNDS + 2):  # the first two rounds warm up
            order = list(sides) if round_index % 2 == 0 else list(sides)[::-1]
            for name in order:
                seconds = batch_seconds(ctx, target, sides[name], scene.worlds)
                if round_index >= 2:
                    times[name].append(seconds)
        # Each round's two batches ran back to back, so their ratio is free of slow drift.
        paired = [f / r for f, r in zip(times["fxcompat"], times["raw"], strict=True)]
        return {
            "raw": statistics.median(times["raw"]),
            "fxcompat": statistics.median(times["fxcompat"]),
            "ratio": statistics.median(paired),
            "difference": difference,
            "covered": covered,
            "scene": scene,
        }
    finally:
        target.release()


def profile(ctx: Any, size: tuple[int, int], sphere: tuple[int, int], draws: int = 2000) -> str:
    """cProfile of `draws` draws of each side: per-draw microseconds of the top functions."""
    scene = Scene(ctx, size, sphere)
    target = RenderTarget(ctx, size)
    out = io.StringIO()
    try:
        ctx.viewport = (0, 0, *size)
        sides = {"fxcompat": fxcompat_draw(scene), "raw": RawDraw(scene).draw}
        worlds = [scene.worlds[i % len(scene.worlds)] for i in range(draws)]
        for name, draw in sides.items():
            one_frame(ctx, target, draw, scene.worlds[0])
            profiler = cProfile.Profile()
            profiler.enable()
            for world in worlds:
                draw(world)
            ctx.finish()
            profiler.disable()
            out.write(f"\ncProfile of {draws} {name} draws, {size[0]}x{size[1]} target, "
                      f"{scene.mesh.vertex_count}-vertex sphere (µs per draw):\n\n")  # fmt: skip
            out.write(profile_table(pstats.Stats(profiler), draws, 25 if name == "fxcompat" else 8))
    finally:
        target.release()
    return out.getvalue()


def profile_table(stats: pstats.Stats, draws: int, limit: int) -> str:
    rows = []
    for (file, line, function), (_, calls, own, total, _) in stats.stats.items():
        where = f"{Path(file).name}:{line}" if line else "built-in"
        rows.append((total, own, calls, f"{function} ({where})"))
    rows.sort(reverse=True)
    per = 1e6 / draws
    lines = ["| function | calls per draw | total µs | own µs |", "|---|---:|---:|---:|"]
    for total, own, calls, name in rows[:limit]:
        lines.append(f"| `{name}` | {calls / draws:.1f} | {total * per:.1f} | {own * per:.1f} |")
    return "\n".join(lines) + "\n"


# ---- the render command's own costs -------------------------------------------------------

SCALING_SIZES = (256, 512, 1024, 2048)
# (segments, rings) of the spheres: 224, 3,968, 65,024 and 261,120 triangles.
SCALING_SPHERES = ((16, 8), (64, 32), (256, 128), (512, 256))


def lit_normal_map(ctx: Any) -> Any:
    """NormalMap.fx with its brick textures, the demo's camera and a square projection."""
    effect = load_effect(EFFECT, ctx=ctx)
    for name, file in TEXTURES.items():
        effect.parameters[name].set_value(load_texture(ROOT / "textures" / file))
    eye = (0.0, 0.0, 3.0)
    effect.parameters["View"].set_value(xna.create_look_at(eye, (0, 0, 0), (0, 1, 0)))
    projection = xna.create_perspective_field_of_view(np.pi / 4, 1.0, 0.1, 100.0)
    effect.parameters["Projection"].set_value(projection)
    effect.parameters["EyePosition"].set_value(eye)
    effect.parameters["World"].set_value(xna.create_rotation_y(0.5))
    return effect


def render_scaling(
    sizes: Sequence[int] = SCALING_SIZES,
    meshes: Sequence[tuple[int, int]] = SCALING_SPHERES,
    repeats: int = 5,
    clock: Callable[[], float] = time.process_time,
) -> list[tuple[int, int, float]]:
    """(size, triangles, seconds) for every target size (square, `size` pixels a side) and
    sphere of `meshes` ((segments, rings) of `uv_sphere`): the median of `repeats` in-process
    renders of NormalMap with `render_effect`, which makes the target, clears it, draws,
    reads the pixels back and releases it. Each mesh is drawn once untimed first, so its
    vertex channels (the tangent frames) and buffers are built before the clock runs.

    `clock` is this process's CPU time by default (llvmpipe's threads are the process's, and
    CPU time is less disturbed than wall time by other work on the machine); give
    `time.perf_counter` for wall time, which is what a GPU's work shows in.
    """
    ctx = shared_context()
    effect = lit_normal_map(ctx)
    results = []
    for segments, rings in meshes:
        mesh = y_up(uv_sphere(segments, rings))
        render_effect(effect, mesh, (64, 64))
        for size in sizes:
            times = []
            for _ in range(repeats):
                start = clock()
                render_effect(effect, mesh, (size, size))
                times.append(clock() - start)
            results.append((size, mesh.face_count, statistics.median(times)))
    return results


PNG_SIZES = (512, 1024, 2048)
PNG_OPTIONS: tuple[tuple[str, dict[str, Any]], ...] = (
    *((f"level {level}", {"compress_level": level}) for level in range(10)),
    ("optimize", {"optimize": True}),
)


def png_levels(
    sizes: Sequence[int] = PNG_SIZES, repeats: int = 3
) -> list[tuple[int, str, float, int]]:
    """(size, option, seconds, bytes): Pillow's PNG encoding of a NormalMap render of each size
    at every zlib level and with `optimize`, the median CPU seconds of `repeats` encodings and
    the file's size; every file is decoded and checked to hold the render's pixels."""
    from PIL import Image

    effect = lit_normal_map(shared_context())
    sphere = y_up(uv_sphere())
    rows = []
    for size in sizes:
        image = render_effect(effect, sphere, (size, size))
        for label, options in PNG_OPTIONS:
            times, data = [], b""
            for _ in range(repeats):
                buffer = io.BytesIO()
                start = time.process_time()
                Image.fromarray(image, "RGBA").save(buffer, format="PNG", **options)
                times.append(time.process_time() - start)
                data = buffer.getvalue()
            assert np.array_equal(np.asarray(Image.open(io.BytesIO(data))), image), label
            rows.append((size, label, statistics.median(times), len(data)))
    return rows


def scaling_table(rows: list[tuple[int, int, float]]) -> str:
    lines = [
        "| target | sphere triangles | CPU time per render |",
        "|---|---:|---:|",
        *(f"| {s}x{s} | {t:,} | {sec * 1e3:.1f} ms |" for s, t, sec in rows),
    ]
    return "\n".join(lines) + "\n"


def png_table(rows: list[tuple[int, str, float, int]]) -> str:
    raw = {size: size * size * 4 for size, *_ in rows}
    lines = [
        "| render | option | CPU time | file | of the pixels' bytes |",
        "|---|---|---:|---:|---:|",
        *(
            f"| {s}x{s} | {label} | {sec * 1e3:.1f} ms | {n / 1024:,.0f} KiB | "
            f"{n / raw[s] * 100:.1f} % |"
            for s, label, sec, n in rows
        ),
    ]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", action="store_true", help="add cProfile breakdowns")
    parser.add_argument("--scaling", action="store_true", help="only: a render's time by size")
    parser.add_argument("--png", action="store_true", help="only: PNG encoding by zlib level")
    args = parser.parse_args()
    if args.scaling or args.png:
        if args.scaling:
            print(scaling_table(render_scaling()))
        if args.png:
            print(png_table(png_levels()))
        return
    ctx = shared_context()
    results = [(size, sphere, measure(ctx, size, sphere)) for size, sphere in CASES]
    lines = [
        "# Runtime benchmark",
        "",
        f"`effects/NormalMap.fx` with its textures on a sphere. Driver: {renderer_name(ctx)}. "
        f"Median per-draw time of {ROUNDS} rounds of {DRAWS_PER_ROUND} draws per side.",
        "",
        "| target | sphere | raw moderngl | fxcompat apply() + draw() | overhead | ratio "
        "| max pixel difference |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    for (width, height), _, r in results:
        mesh = r["scene"].mesh
        lines.append(
            f"| {width}x{height} | {mesh.vertex_count} vertices, {mesh.face_count} triangles "
            f"| {r['raw'] * 1e6:.1f} µs | {r['fxcompat'] * 1e6:.1f} µs "
            f"| {(r['fxcompat'] - r['raw']) * 1e6:+.1f} µs | {r['ratio']:.2f}x "
            f"| {r['difference']} ({r['covered']} pixels drawn) |"
        )
    ratios = ", ".join(
        f"{w}x{h} / {r['scene'].mesh.vertex_count} vertices {r['ratio']:.2f}x"
        for (w, h), _, r in results
    )
    lines += [
        "",
        f"Ratios fxcompat / raw measured in this run (median over rounds of the ratio of each "
        f"round's two batches): {ratios} (goal: at most {GOAL}x).",
    ]
    print("\n".join(lines))
    if args.profile:
        size, sphere = CASES[-1]
        print(profile(ctx, size, sphere))


if __name__ == "__main__":
    main()
