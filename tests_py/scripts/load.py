"""Loading and saving: counts and measures of real meshes and a point cloud, a round trip, one snapshot."""
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from _results import DATA, Results  # noqa: E402

r = Results(argv)  # noqa: F821 (`argv`, `scene` and `of` are bound by `openflipper run`)
for name in ("bunny.off", "elephant-with-holes.off", "spot_quadrangulated.obj", "horse.ply"):
    m = scene.load(str(DATA / "meshes" / name))  # noqa: F821
    info = m.info()
    key = name.split(".")[0]
    for k in ("vertices", "edges", "faces", "components", "boundary_loops", "genus", "area", "non_manifold_vertices"):
        r.record(f"{key}.{k}", info[k])
    r.record(f"{key}.volume", info["volume"])
    r.record(f"{key}.bbox_diagonal", np.linalg.norm(np.subtract(info["bbox"][1], info["bbox"][0])))
cloud = scene.load(str(DATA / "pointclouds" / "kitten.xyz"))  # noqa: F821
r.record("kitten.points", cloud.info()["vertices"])

bunny = scene.objects[0]  # noqa: F821
with tempfile.TemporaryDirectory() as tmp:
    for ext in ("ply", "obj", "off", "stl", "om"):
        path = Path(tmp) / f"bunny.{ext}"
        scene.save(bunny, str(path))  # noqa: F821
        again = of.Scene().load(str(path))  # noqa: F821
        r.record(f"roundtrip.{ext}.faces", len(again.faces))
        r.record(f"roundtrip.{ext}.max_point_error", np.abs(np.sort(again.points, 0) - np.sort(bunny.points, 0)).max())

view = scene.view(160, 120)  # noqa: F821
for obj in scene.objects[1:]:  # noqa: F821
    obj.visible = False
view.view_all()
r.snapshot("bunny_shaded", view.snapshot())
r.save()
