"""Rendering benchmark (not a test): prints ratios.

    PYTHONPATH=build/pydev python bench/bench_render.py [--tris 1000000] [--objects 10000]

(1) shaded renderer vs a minimal moderngl program on the same buffers, 1920x1080;
(2) 10,000 small objects: collect/sort/submit ms, draw calls, program/state switches, sorted vs unsorted;
(3) bytes uploaded for a selection change vs a full rebuild;
(4) ACMR before/after meshoptimizer.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import openflipper as of
from openflipper import _core


DATA = Path(__file__).resolve().parents[2] / "shared" / "data"


def real_mesh(scene, n_tris: int):
    """igea (134k triangles) Loop-subdivided by our subdivider until it has about n_tris triangles."""
    mesh = scene.load(str(DATA / "meshes" / "igea.ply"))
    while len(mesh.faces) * 4 <= n_tris * 1.5:
        scene.plugins.subdivider.subdivide(mesh, algorithm="loop", steps=1)
    return mesh


def vertex_normals(P, F):
    N = np.zeros_like(P)
    fn = np.cross(P[F[:, 1]] - P[F[:, 0]], P[F[:, 2]] - P[F[:, 0]])
    for k in range(3):
        np.add.at(N, F[:, k], fn)
    return N / (np.linalg.norm(N, axis=1, keepdims=True) + 1e-30)


# The baseline's shader is the shaded renderer's smooth Blinn-Phong: the same three default lights, ambient,
# specular and shininess (cpp/render/renderer.cpp default_lights, shader_gen.cpp), nothing else.
BASELINE_VS = """#version 330 core
in vec3 p; in vec3 n; uniform mat4 mvp; uniform mat4 mv; out vec3 vn; out vec3 ve;
void main() { vec4 e = mv * vec4(p, 1); ve = e.xyz; vn = mat3(mv) * n; gl_Position = mvp * vec4(p, 1); }"""
BASELINE_FS = """#version 330 core
in vec3 vn; in vec3 ve; out vec4 c;
uniform vec3 light_dir[3]; uniform vec3 light_color[3]; uniform vec3 base; uniform vec3 specular;
uniform float ambient; uniform float shininess;
void main() {
  vec3 n = normalize(vn); if (!gl_FrontFacing) n = -n; vec3 v = normalize(-ve); vec3 lit = base * ambient;
  for (int i = 0; i < 3; ++i) {
    vec3 l = normalize(light_dir[i]); float d = max(dot(n, l), 0.0); vec3 h = normalize(l + v);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
    lit += light_color[i] * (base * d + specular * s);
  }
  c = vec4(lit, 1);
}"""


def once(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def timed(fn, reps):
    fn()
    t = time.perf_counter()
    for _ in range(reps):
        fn()
    return (time.perf_counter() - t) / reps


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tris", type=int, default=1_000_000)
    ap.add_argument("--objects", type=int, default=10_000)
    ap.add_argument("--reps", type=int, default=7)
    args = ap.parse_args()

    scene = of.Scene()
    mesh = real_mesh(scene, args.tris)
    view = scene.view(1920, 1080)
    view.draw_mode = "smooth"
    view.view_all()
    info = _core.render_context_info()
    print(f"context: {info['description']}")
    # Both sides are timed render + read back of the 1920x1080 color image: the read-back waits for the GPU,
    # so each frame is measured to completion, and both copy the same 8 MB.

    # (1) minimal moderngl baseline: the same vertex/index data and an equivalent shader
    import moderngl

    # On our (current) context, as a Python plug-in would: one context, so neither side pays for switches.
    view.snapshot()
    ctx = moderngl.create_context()
    P = np.asarray(mesh.points, dtype="f4")
    F = np.asarray(mesh.faces, dtype="u4")
    N = vertex_normals(P.astype(np.float64), F.astype(np.int64)).astype("f4")
    prog = ctx.program(vertex_shader=BASELINE_VS, fragment_shader=BASELINE_FS)
    prog["light_dir"].write(np.array([[0, 0, 1], [0.6, 0.7, 0.4], [-0.7, -0.2, 0.5]], "f4").tobytes())
    prog["light_color"].write(np.array([[0.55] * 3, [0.3] * 3, [0.2, 0.2, 0.22]], "f4").tobytes())
    prog["base"].value, prog["specular"].value = (0.75, 0.75, 0.78), (0.3, 0.3, 0.3)
    prog["ambient"].value, prog["shininess"].value = 0.15, 32.0
    vao = ctx.vertex_array(prog, [(ctx.buffer(P.tobytes()), "3f", "p"), (ctx.buffer(N.tobytes()), "3f", "n")],
                           ctx.buffer(F.tobytes()))
    prog["mv"].write(view.view_matrix.astype("f4").T.copy().tobytes())
    prog["mvp"].write((view.projection_matrix @ view.view_matrix).astype("f4").T.copy().tobytes())
    fbo = ctx.simple_framebuffer((1920, 1080))

    def baseline():
        fbo.use()
        ctx.enable(moderngl.DEPTH_TEST)
        fbo.clear(1, 1, 1, 1)
        vao.render()
        img = np.frombuffer(fbo.read(components=4), np.uint8).reshape(1080, 1920, 4)
        return img[::-1].copy()
    # Interleaved, best of reps: the machine is shared, and the minimum is the least disturbed frame of each.
    ours_t, base_t = [], []
    view.snapshot(), baseline()
    for _ in range(args.reps):
        ours_t.append(once(view.snapshot))
        base_t.append(once(baseline))
    ours, base = min(ours_t), min(base_t)
    print(f"(1) {len(F)} triangles of igea (Loop-subdivided), 1920x1080, render + read back: shaded {ours*1e3:.1f} ms,"
          f" moderngl {base*1e3:.1f} ms, ratio {ours/base:.3f} (target <= 1.15)")
    print(f"    {ctx.info['GL_RENDERER']} (moderngl) / {info['description']} (ours)")

    # (3) selection vs full upload
    full = _core.gpu_upload_bytes(mesh)
    mesh.update(of.Update.TOPOLOGY)
    full = _core.gpu_update(mesh)
    sel = mesh.selection.faces
    sel[: len(sel) // 3] = True
    mesh.selection.faces = sel
    mesh.update(of.Update.SELECTION)
    sel_bytes = _core.gpu_update(mesh)
    print(f"(3) selection update {sel_bytes} B vs full rebuild {full} B: ratio {sel_bytes/full:.4f} (target <= 0.05)")

    # (4) ACMR
    st = _core.gpu_index_stats(mesh)
    print(f"(4) ACMR before {st['acmr_before']:.3f} after {st['acmr_after']:.3f}: ratio {st['acmr_after']/st['acmr_before']:.3f}")

    # (2) many small objects
    small = of.Scene()
    tri = np.array([[0, 0, 0], [0.01, 0, 0], [0, 0.01, 0]], dtype=np.float64)
    for i in range(args.objects):
        m = of.TriangleMesh.from_arrays(tri + np.array([i % 100, i // 100, 0]) * 0.02, np.array([[0, 1, 2]], dtype=np.int64))
        small.add(m)
    v2 = small.view(640, 480)
    runs = {}
    for name, sorted_ in (("sorted", True), ("unsorted", False)):
        v2._v.sorted = sorted_
        v2.draw_mode = "flat+wireframe"
        v2.render()
        best = None
        for _ in range(3):  # the least disturbed of three frames
            t = time.perf_counter()
            v2.render()
            wall = time.perf_counter() - t
            s = dict(v2.stats(), wall_ms=wall * 1e3, cpu_ms=sum(v2.stats()[k] for k in ("collect_ms", "sort_ms", "submit_ms")))
            best = s if best is None or s["cpu_ms"] < best["cpu_ms"] else best
        runs[name] = s = best
        print(f"(2) {args.objects} objects {name}: collect {s['collect_ms']:.1f} ms, sort {s['sort_ms']:.1f} ms, submit {s['submit_ms']:.1f} ms"
              f" (CPU {s['cpu_ms']:.1f} ms), frame {s['wall_ms']:.1f} ms, draws {s['draw_calls']}, program switches"
              f" {s['program_switches']}, state changes {s['state_changes']}")
    a, b = runs["sorted"], runs["unsorted"]
    print(f"(2) sorted / unsorted: CPU collect+sort+submit {a['cpu_ms'] / b['cpu_ms']:.3f}, frame {a['wall_ms'] / b['wall_ms']:.3f},"
          f" program switches {a['program_switches']}/{b['program_switches']}, state changes {a['state_changes']}/{b['state_changes']},"
          f" draw calls {a['draw_calls']}/{b['draw_calls']}")


if __name__ == "__main__":
    main()
