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

import numpy as np

import openflipper as of
from openflipper import _core


def grid_mesh(n_tris: int):
    k = max(2, int(np.sqrt(n_tris / 2)))
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, k + 1), np.linspace(0.2, np.pi - 0.2, k + 1))
    V = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)], -1).reshape(-1, 3)
    i = np.arange(k)[None, :] + (k + 1) * np.arange(k)[:, None]
    a, b, c, d = i, i + 1, i + k + 1, i + k + 2
    F = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)])
    rng = np.random.default_rng(1)
    F = F[rng.permutation(len(F))]  # scramble so the optimizer has work to do
    return of.TriangleMesh.from_arrays(V, F.astype(np.int64))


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
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()

    scene = of.Scene()
    mesh = scene.add(grid_mesh(args.tris))
    view = scene.view(1920, 1080)
    view.draw_mode = "smooth"
    info = _core.render_context_info()
    print(f"context: {info['description']}")
    # note: view.render() issues the frame without glFinish; the baseline calls ctx.finish()
    ours = timed(lambda: view.render(), args.reps)

    # (1) minimal moderngl baseline: same vertex/index data, equivalent Blinn-Phong-ish shader
    import moderngl
    import sys
    sys.path.insert(0, str(__import__("pathlib").Path(of.__file__).parent / "plugins_py"))
    from postproc_grayscale import _EglLoader
    moderngl.init_context(_EglLoader())
    ctx = moderngl.get_context()
    P = mesh.points.astype("f4")
    F = np.asarray(mesh.faces, dtype="u4")
    N = np.zeros_like(P)
    fn = np.cross(P[F[:, 1]] - P[F[:, 0]], P[F[:, 2]] - P[F[:, 0]])
    for k in range(3):
        np.add.at(N, F[:, k], fn)
    N /= np.linalg.norm(N, axis=1, keepdims=True) + 1e-30
    prog = ctx.program(vertex_shader="""#version 330 core
in vec3 p; in vec3 n; uniform mat4 mvp; uniform mat4 mv; out vec3 vn; out vec3 ve;
void main(){ vec4 e = mv*vec4(p,1); ve=e.xyz; vn=mat3(mv)*n; gl_Position = mvp*vec4(p,1);} """,
                       fragment_shader="""#version 330 core
in vec3 vn; in vec3 ve; out vec4 c;
void main(){ vec3 n=normalize(vn); if(!gl_FrontFacing) n=-n; vec3 v=normalize(-ve); vec3 lit=vec3(0.11);
 for(int i=0;i<3;++i){ vec3 l=normalize(vec3(0.0,0.0,1.0)); float d=max(dot(n,l),0.0);
 lit+=0.5*(vec3(0.75)*d+vec3(0.3)*pow(max(dot(n,normalize(l+v)),0.0),32.0)); } c=vec4(lit,1);} """)
    vao = ctx.vertex_array(prog, [(ctx.buffer(P.tobytes()), "3f", "p"), (ctx.buffer(N.tobytes()), "3f", "n")], ctx.buffer(F.tobytes()))
    mv = view.view_matrix.astype("f4")
    prog["mv"].write(mv.T.copy().tobytes())
    prog["mvp"].write((view.projection_matrix @ view.view_matrix).astype("f4").T.copy().tobytes())
    fbo = ctx.simple_framebuffer((1920, 1080))

    def baseline():
        fbo.use()
        ctx.enable(moderngl.DEPTH_TEST)
        fbo.clear(1, 1, 1, 1)
        vao.render()
        ctx.finish()
    base = timed(baseline, args.reps)
    print(f"(1) {len(F)} triangles 1920x1080: shaded {ours*1e3:.1f} ms, moderngl {base*1e3:.1f} ms, ratio {ours/base:.3f} (target <= 1.15)")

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
    for name, sorted_ in (("sorted", True), ("unsorted", False)):
        v2._v.sorted = sorted_
        v2.draw_mode = "flat+wireframe"
        v2.render()
        t = time.perf_counter()
        v2.render()
        wall = time.perf_counter() - t
        s = v2.stats()
        print(f"(2) {args.objects} objects {name}: collect {s['collect_ms']:.1f} ms, sort {s['sort_ms']:.1f} ms, submit {s['submit_ms']:.1f} ms,"
              f" frame {wall*1e3:.1f} ms, draws {s['draw_calls']}, program switches {s['program_switches']}, state changes {s['state_changes']}")


if __name__ == "__main__":
    main()
