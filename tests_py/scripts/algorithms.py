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

# Hole filling: no boundary left, still manifold, genus kept.
holes = scene.load(str(DATA / "meshes" / "elephant-with-holes.off"))  # noqa: F821
before = holes.info()
p.holefiller.fill_all_holes(holes)
after = holes.info()
r.record("holefiller.boundary_loops_before", before["boundary_loops"])
r.record("holefiller.boundary_loops", after["boundary_loops"])
r.record("holefiller.non_manifold", after["non_manifold_edges"] + after["non_manifold_vertices"])
r.record("holefiller.genus", after["genus"])

# Isotropic remeshing: edge lengths near the target.
remeshed = scene.load(str(DATA / "meshes" / "bunny.off"))  # noqa: F821
target = 0.01 * np.linalg.norm(np.ptp(remeshed.points, axis=0))
p.remesher.isotropic(remeshed, edge_length=target)
E = np.array([[remeshed.faces[:, i], remeshed.faces[:, (i + 1) % 3]] for i in range(3)]).transpose(0, 2, 1).reshape(-1, 2)
lengths = np.linalg.norm(remeshed.points[E[:, 0]] - remeshed.points[E[:, 1]], axis=1)
r.record("remesh.mean_edge_ratio", lengths.mean() / target)
r.record("remesh.within_20_percent", np.mean(np.abs(lengths / target - 1) <= 0.2))

# Curvature on a sphere of radius 2: H = 1/2, K = 1/4.
ball = p.primitives.sphere(radius=2.0, subdivisions=4)
r.record("curvature.mean_H", np.mean(p.curvature.mean(ball)))
r.record("curvature.mean_K", np.mean(p.curvature.gaussian(ball)))

# Mesh comparison: a sphere against itself scaled by 1.01 (offset 0.01 everywhere).
unit = p.primitives.sphere(subdivisions=4)
scaled = p.primitives.sphere(radius=1.01, subdivisions=4)
d = p.meshcompare.compare(unit, scaled)
r.record("meshcompare.hausdorff", d["hausdorff"])
r.record("meshcompare.mean", d["mean"])

# Repair: a soup of duplicated corners welds back to the closed mesh.
soup_v = bunny.points[bunny.faces.reshape(-1)]
soup = scene.add(of.TriangleMesh.from_arrays(soup_v, np.arange(len(soup_v)).reshape(-1, 3)))  # noqa: F821
p.repair.merge_duplicate_vertices(soup)
r.record("repair.vertices", soup.info()["vertices"])
r.record("repair.boundary_loops", soup.info()["boundary_loops"])

for obj in scene.objects:  # noqa: F821
    obj.visible = obj is bunny
view = scene.view(160, 120)  # noqa: F821
view.view_all()
view.draw_mode = "flat+wireframe"
r.snapshot("bunny_decimated", view.snapshot())
for obj in scene.objects:  # noqa: F821
    obj.visible = obj is holes
view.view_all()
view.draw_mode = "smooth"
r.snapshot("elephant_filled", view.snapshot())
r.save()
