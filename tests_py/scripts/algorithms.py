"""Algorithms: every processing plug-in on real meshes and primitives, with undo, and snapshots of results."""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from _results import DATA, Results  # noqa: E402

r = Results(argv)  # noqa: F821 (`argv`, `scene` and `of` are bound by `openflipper run`)
p = scene.plugins  # noqa: F821


def radial_spread(m):
    d = np.linalg.norm(m.points, axis=1)
    return d.std() / d.mean()


# Primitives: analytic counts and measures.
for name, obj in (("cube", p.primitives.cube()), ("ico_sphere", p.primitives.sphere(subdivisions=3)),
                  ("uv_sphere", p.primitives.sphere(kind="uv", segments=24, rings=12)), ("torus", p.primitives.torus()),
                  ("cylinder", p.primitives.cylinder()), ("cone", p.primitives.cone()), ("plane", p.primitives.plane())):
    info = obj.info()
    for k in ("vertices", "faces", "genus", "boundary_loops", "area"):
        r.record(f"{name}.{k}", info[k])
    r.record(f"{name}.volume", info["volume"])

# Decimation to an exact count, with an error bound, and undo.
bunny = scene.load(str(DATA / "meshes" / "bunny.off"))  # noqa: F821
original = bunny.points.copy()
p.decimater.decimate(bunny, vertices=1000)
r.record("decimate.vertices", bunny.info()["vertices"])
r.record("decimate.faces", bunny.info()["faces"])
scene.undo(bunny)  # noqa: F821
r.record("decimate.undo_identical", bool(np.array_equal(bunny.points, original)))
p.decimater.decimate(bunny, faces=2000)
r.record("decimate_faces.faces", bunny.info()["faces"])

# Loop subdivision: counts follow V' = V + E, F' = 4F.
sphere = p.primitives.sphere(subdivisions=1)
before = sphere.info()
p.subdivider.subdivide(sphere, algorithm="loop", steps=2)
r.record("loop.vertices", sphere.info()["vertices"])
r.record("loop.faces_ratio", sphere.info()["faces"] / before["faces"])
r.record("loop.radial_spread", radial_spread(sphere))
for algorithm in ("sqrt3", "interpolating_sqrt3", "modified_butterfly", "midpoint"):
    m = p.primitives.sphere(subdivisions=1)
    p.subdivider.subdivide(m, algorithm=algorithm, steps=1)
    r.record(f"{algorithm}.faces", m.info()["faces"])
quads = scene.load(str(DATA / "meshes" / "spot_quadrangulated.obj"))  # noqa: F821
p.subdivider.subdivide(quads, algorithm="catmull_clark", steps=1)
r.record("catmull_clark.faces", quads.info()["faces"])

# Smoothing a noised sphere lowers the noise and keeps the volume.
noisy = p.primitives.sphere(subdivisions=4)
rng = np.random.default_rng(7)
noisy.points[:] += rng.normal(scale=0.02, size=noisy.points.shape)
noisy.update(of.Update.GEOMETRY)  # noqa: F821
volume_before, spread_before = noisy.info()["volume"], radial_spread(noisy)
p.smoother.smooth(noisy, iterations=10, component="tangential_normal", continuity="C0")
r.record("smooth.noise_ratio", radial_spread(noisy) / spread_before)
r.record("smooth.volume_ratio", noisy.info()["volume"] / volume_before)

for obj in scene.objects:  # noqa: F821
    obj.visible = obj is bunny
view = scene.view(160, 120)  # noqa: F821
view.view_all()
view.draw_mode = "flat+wireframe"
r.snapshot("bunny_decimated", view.snapshot())
r.save()
