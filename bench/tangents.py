"""Tangent-frame benchmark: fxcompat's XNA and MikkTSpace modes beside MikkTSpace's C.

1. **1M triangles.** The 1000 x 500 torus (1,000,000 triangles, float32 like MeshData) in both
   modes, beside the reference C on the same mesh in the same run: pymikktspace 0.3.0 (the C
   called through per-corner Python callbacks, which is what a Python user gets) and the same
   mikktspace.c compiled here with a small C driver of ours (`make setup` keeps the sources in
   .venv/mikktspace-c; the row is left out without them or without gcc). The reference gets
   the mesh de-indexed, counter-clockwise, as its header asks. Prints the times, their ratios
   and how far our MikkTSpace frames are from the reference's on its corners.
2. **Speed against error.** The analytic torus at N = 16 ... 512 (N x N/2 quads) and the same
   torus with jittered grid lines (an irregular mesh): time and max / mean angular error of
   the interior tangents against the analytic frame, per mode and for the reference C, as
   markdown tables, and `bench/tangents.svg`, a log-log plot of error against time.

Writes `bench/tangents.md` and prints the same text. Run with `make bench`.
"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fxcompat.content import tangent_frames, torus  # noqa: E402
from tests.tangent_cases import (  # noqa: E402
    analytic_tangents,
    angle_in_normal_plane,
    arrays_of,
    jittered_torus,
)

MIKK_C = ROOT / ".venv" / "mikktspace-c"
SIZES = (16, 32, 64, 128, 256, 512)
REPEATS = 5
GOAL_SECONDS, GOAL_RATIO = 1.0, 3.0

# Our driver for the reference C: the interface callbacks read de-indexed float arrays.
DRIVER = r"""
#include "mikktspace.h"
typedef struct { int faces; const float *p, *n, *t; float *out; } Mesh;
static Mesh *mesh(const SMikkTSpaceContext *c) { return (Mesh *)c->m_pUserData; }
static int faces(const SMikkTSpaceContext *c) { return mesh(c)->faces; }
static int corners(const SMikkTSpaceContext *c, const int f) { (void)c; (void)f; return 3; }
static void copy(float *to, const float *from, int k)
{ for (int i = 0; i < k; ++i) to[i] = from[i]; }
static void position(const SMikkTSpaceContext *c, float o[], const int f, const int v)
{ copy(o, mesh(c)->p + 3 * (3 * f + v), 3); }
static void normal(const SMikkTSpaceContext *c, float o[], const int f, const int v)
{ copy(o, mesh(c)->n + 3 * (3 * f + v), 3); }
static void texcoord(const SMikkTSpaceContext *c, float o[], const int f, const int v)
{ copy(o, mesh(c)->t + 2 * (3 * f + v), 2); }
static void store(const SMikkTSpaceContext *c, const float t[], const float s, const int f,
                  const int v)
{ float *o = mesh(c)->out + 4 * (3 * f + v); copy(o, t, 3); o[3] = s; }
int fx_tangents(int count, const float *p, const float *n, const float *t, float *out) {
    SMikkTSpaceInterface i = {faces, corners, position, normal, texcoord, store, 0};
    Mesh m = {count, p, n, t, out};
    SMikkTSpaceContext c = {&i, &m};
    return genTangSpaceDefault(&c);
}
"""

Mesh = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
Corners = tuple[np.ndarray, np.ndarray]  # per-corner tangents (3m, 3), signs (3m,)


def best_seconds(run: Callable[[], object], repeats: int = REPEATS) -> tuple[float, Any]:
    """Fastest of `repeats` runs (the machine is shared: the minimum is the least disturbed)."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - start)
    return min(times), result


def de_indexed(mesh: Mesh) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
    """The reference's input: one vertex per corner, counter-clockwise, float32, flat."""
    positions, normals, uvs, faces = mesh
    corners = faces[:, ::-1].ravel()

    def flat(values: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(values[corners], dtype=np.float32)

    return len(faces), flat(positions), flat(normals), flat(uvs)


def from_reference(out: np.ndarray) -> Corners:
    """Per-corner (tangent, sign) in our corner order from the reference's output."""
    frames = out.reshape(-1, 3, 4)[:, ::-1].reshape(-1, 4).astype(np.float64)
    return frames[:, :3], frames[:, 3]


class CDriver:
    """mikktspace.c compiled with our driver, called through ctypes (None if not buildable)."""

    def __init__(self, work: Path):
        self.library: Any = None
        compiler = shutil.which("gcc") or shutil.which("cc")
        if compiler is None or not (MIKK_C / "mikktspace.c").exists():
            self.missing = "gcc or .venv/mikktspace-c (make setup) missing"
            return
        (work / "driver.c").write_text(DRIVER)
        library = work / "libmikk.so"
        subprocess.run([compiler, "-O2", "-shared", "-fPIC", f"-I{MIKK_C}", str(work / "driver.c"),
                        str(MIKK_C / "mikktspace.c"), "-lm", "-o", str(library)],
                       check=True, capture_output=True)  # fmt: skip
        self.library = ctypes.CDLL(str(library))
        self.missing = ""

    def __call__(self, mesh: Mesh) -> Corners:
        count, positions, normals, uvs = de_indexed(mesh)
        out = np.zeros((3 * count, 4), dtype=np.float32)
        pointer = ctypes.POINTER(ctypes.c_float)
        arrays = [a.ctypes.data_as(pointer) for a in (positions, normals, uvs, out)]
        if not self.library.fx_tangents(count, *arrays):
            raise RuntimeError("genTangSpaceDefault failed")
        return from_reference(out)


def pymikktspace(mesh: Mesh) -> Corners | None:
    try:
        import mikktspace  # type: ignore[import-not-found]
    except ImportError:
        return None
    count, positions, normals, uvs = de_indexed(mesh)
    out = mikktspace.gen_default(range(3 * count), positions.ravel(), normals.ravel(), uvs.ravel())
    return from_reference(np.frombuffer(out, dtype=np.float32))


def ours(mesh: Mesh, mode: str) -> Corners:
    frames = tangent_frames(*mesh, mode=mode)
    corners = frames.faces.ravel()
    return frames.tangents[corners].astype(np.float64), frames.handedness[corners].astype(float)


def interior_error(mesh: Mesh, corners: Corners) -> tuple[float, float]:
    """Max and mean angle (degrees) between corner tangents and the analytic frame, over the
    corners of interior vertices (off the u and v seams)."""
    _, normals, uvs, faces = mesh
    vertex = faces.ravel()
    u, v = uvs[vertex, 0], uvs[vertex, 1]
    inside = (u > 0) & (u < 1) & (v > 0) & (v < 1)
    error = angle_in_normal_plane(
        corners[0][inside], analytic_tangents(uvs[vertex[inside]]), normals[vertex[inside]]
    )
    return float(error.max()), float(error.mean())


def agreement(mesh: Mesh, a: Corners, b: Corners) -> tuple[float, float]:
    """Max angle (degrees) between two per-corner tangent sets, and the share of equal signs."""
    normals = mesh[1][mesh[3].ravel()]
    error = angle_in_normal_plane(a[0], b[0], normals)
    return float(error.max()), float(np.mean(a[1] == b[1]))


def analytic_torus(segments: int) -> Mesh:
    return arrays_of(torus(segments=segments, rings=segments // 2))


FIRST_CALL = """
import sys, time
sys.path.insert(0, {root!r})
from fxcompat.content import tangent_frames, torus
import fxcompat.content.mikktspace
mesh = torus(segments=1000, rings=500)
start = time.perf_counter()
tangent_frames(mesh.positions, mesh.normals, mesh.uvs, mesh.faces, mode={mode!r})
print(time.perf_counter() - start)
"""


def first_call(mode: str) -> float:
    """Seconds of the first call in a fresh process: its temporaries still have to be paged
    in (the process's allocator has no freed memory to reuse yet), which the later calls of
    `best_seconds` do not pay."""
    code = FIRST_CALL.format(root=str(ROOT), mode=mode)
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return float(out.stdout.split()[-1])


def million(driver: CDriver) -> list[str]:
    mesh = arrays_of(torus(segments=1000, rings=500))
    float32_mesh: Mesh = tuple(  # type: ignore[assignment]
        a.astype(np.float32) if a.dtype.kind == "f" else a for a in mesh
    )
    xna, _ = best_seconds(lambda: tangent_frames(*float32_mesh, mode="xna"))
    mikk, corners = best_seconds(lambda: ours(float32_mesh, "mikktspace"))
    rows = [
        f"| fxcompat, XNA mode | {xna:.3f} s | {first_call('xna'):.3f} s | |",
        f"| fxcompat, MikkTSpace mode | {mikk:.3f} s | {first_call('mikktspace'):.3f} s | |",
    ]
    notes = []
    if driver.library is not None:
        start = time.perf_counter()
        driver(mesh)
        c_first = time.perf_counter() - start
        c_time, c_corners = best_seconds(lambda: driver(mesh), 3)
        worst, signs = agreement(mesh, corners, c_corners)
        rows.append(f"| mikktspace.c (-O2, our C driver) | {c_time:.3f} s | {c_first:.3f} s "
                    f"| {mikk / c_time:.2f}x |")  # fmt: skip
        notes.append(f"MikkTSpace mode / C = {mikk / c_time:.2f}x (goal <= {GOAL_RATIO:.0f}x); "
                     f"frames within {worst:.2g} degrees of the C's, signs equal on "
                     f"{signs:.1%} of the corners.")  # fmt: skip
    else:
        rows.append(f"| mikktspace.c | not run: {driver.missing} | | |")
    start = time.perf_counter()
    peer = pymikktspace(mesh)
    py_time = time.perf_counter() - start
    if peer is not None:
        rows.append(f"| pymikktspace 0.3.0 (one run) | | {py_time:.1f} s | {mikk / py_time:.3f}x |")
        notes.append(f"pymikktspace / MikkTSpace mode = {py_time / mikk:.0f}x.")
    else:
        rows.append("| pymikktspace 0.3.0 | not installed (make setup builds it) | | |")
    goal = "meets" if mikk <= GOAL_SECONDS and xna <= GOAL_SECONDS else "misses"
    goal += " (best times)"
    return [
        "## 1M triangles",
        "",
        "The 1000 x 500 torus, 1,000,000 triangles and 501,501 vertices, float32. Best: the "
        f"fastest of {REPEATS} runs (3 for the C) in one process; first: the first call in a "
        "fresh process. The ratio is of the best times.",
        "",
        "| implementation | best | first | MikkTSpace mode / this |",
        "|---|---:|---:|---:|",
        *rows,
        "",
        f"This run {goal} the goal of {GOAL_SECONDS:.0f} s per mode. " + " ".join(notes),
    ]


def sweep(
    name: str, make: Callable[[int], Mesh], driver: CDriver
) -> tuple[list[str], dict[str, Any]]:
    """Markdown rows and plot series of time and interior error against N."""
    series: dict[str, list[tuple[float, float, int]]] = {"XNA": [], "MikkTSpace": [], "C": []}
    rows = []
    for n in SIZES:
        mesh = make(n)
        cells = []
        runs: list[tuple[str, Callable[[Mesh], Corners]]] = [
            ("XNA", lambda m: ours(m, "xna")),
            ("MikkTSpace", lambda m: ours(m, "mikktspace")),
        ]
        if driver.library is not None:
            runs.append(("C", driver))
        for label, run in runs:
            seconds, corners = best_seconds(lambda run=run, mesh=mesh: run(mesh), 3)
            worst, mean = interior_error(mesh, corners)
            series[label].append((seconds, worst, n))
            cells.append(f"{seconds * 1000:.1f} ms | {worst:.3g} | {mean:.3g}")
        rows.append(f"| {n} | {len(mesh[3]):,} | " + " | ".join(cells) + " |")
    labels = [label for label in series if series[label]]
    header = "| N | triangles | " + " | ".join(f"{s} time | max ° | mean °" for s in labels) + " |"
    lines = [
        f"### {name}",
        "",
        header,
        "|---:|---:|" + "---:|---:|---:|" * len(labels),
        *rows,
        "",
    ]
    return lines, {label: series[label] for label in labels}


def svg_plot(panels: list[tuple[str, dict[str, Any]]]) -> str:
    """Log-log error against time, one panel per sweep, one line per implementation."""
    width, height, margin = 420, 320, 56
    colours = {"XNA": "#c0392b", "MikkTSpace": "#2471a3", "C": "#229954"}
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width * len(panels)}" '
             f'height="{height}" font-family="sans-serif" font-size="11">']  # fmt: skip
    for index, (title, series) in enumerate(panels):
        x0 = index * width
        points = [p for line in series.values() for p in line]
        times = np.log10([max(p[0], 1e-6) for p in points])
        errors = np.log10([max(p[1], 1e-9) for p in points])
        tx = (np.floor(times.min()), np.ceil(times.max()))
        ey = (np.floor(errors.min()), np.ceil(errors.max()))

        def px(t: float, x0: float = x0, tx: tuple[float, float] = tx) -> float:
            return (
                x0 + margin + (np.log10(t) - tx[0]) / max(tx[1] - tx[0], 1) * (width - 1.5 * margin)
            )

        def py(e: float, ey: tuple[float, float] = ey) -> float:
            span = max(ey[1] - ey[0], 1)
            return (
                height - margin - (np.log10(max(e, 1e-9)) - ey[0]) / span * (height - 1.6 * margin)
            )

        parts.append(f'<text x="{x0 + width / 2}" y="16" text-anchor="middle" '
                     f'font-size="13">{title}</text>')  # fmt: skip
        for decade in range(int(tx[0]), int(tx[1]) + 1):
            x = px(10.0**decade)
            parts.append(f'<line x1="{x}" y1="{margin * 0.6}" x2="{x}" y2="{height - margin}" '
                         f'stroke="#ddd"/><text x="{x}" y="{height - margin + 14}" '
                         f'text-anchor="middle">{_seconds(10.0**decade)}</text>')  # fmt: skip
        for decade in range(int(ey[0]), int(ey[1]) + 1):
            y = py(10.0**decade)
            parts.append(f'<line x1="{x0 + margin}" y1="{y}" x2="{x0 + width - margin / 2}" '
                         f'y2="{y}" stroke="#ddd"/><text x="{x0 + margin - 4}" y="{y + 4}" '
                         f'text-anchor="end">1e{decade}°</text>')  # fmt: skip
        parts.append(f'<text x="{x0 + width / 2}" y="{height - 12}" text-anchor="middle">time '
                     f'(log)</text><text x="{x0 + 14}" y="{height / 2}" transform="rotate(-90 '
                     f'{x0 + 14} {height / 2})" text-anchor="middle">max interior error '
                     "(log)</text>")  # fmt: skip
        for row, (label, line) in enumerate(series.items()):
            colour = colours[label]
            path = " ".join(f"{px(t):.1f},{py(e):.1f}" for t, e, _ in line)
            parts.append(f'<polyline points="{path}" fill="none" stroke="{colour}" '
                         'stroke-width="1.5"/>')  # fmt: skip
            for t, e, n in line:
                parts.append(f'<circle cx="{px(t):.1f}" cy="{py(e):.1f}" r="2.5" '
                             f'fill="{colour}"><title>N={n}</title></circle>')  # fmt: skip
            ly = margin * 0.6 + 14 * row
            parts.append(f'<text x="{x0 + width - margin / 2}" y="{ly}" text-anchor="end" '
                         f'fill="{colour}">{label}</text>')  # fmt: skip
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def _seconds(value: float) -> str:
    return f"{value * 1000:g} ms" if value < 1 else f"{value:g} s"


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        driver = CDriver(Path(tmp))
        lines = ["# Tangent-frame benchmark", "", *million(driver), ""]
        lines += [
            "## Speed against error",
            "",
            "Interior tangents (off the seams) against the analytic frame, degrees, fastest of "
            "3 runs. N x N/2 quads, 2 triangles each.",
            "",
        ]
        regular, regular_series = sweep("Torus", analytic_torus, driver)
        jittered, jittered_series = sweep("Jittered torus", jittered_torus, driver)
    lines += regular + jittered
    (ROOT / "bench" / "tangents.svg").write_text(
        svg_plot([("Torus", regular_series), ("Jittered torus", jittered_series)]), encoding="utf-8"
    )
    lines.append("Plot: `bench/tangents.svg` (max interior error against time, log-log).")
    report = "\n".join(lines) + "\n"
    (ROOT / "bench" / "tangents.md").write_text(report, encoding="utf-8")
    print(report)


if __name__ == "__main__":
    main()
