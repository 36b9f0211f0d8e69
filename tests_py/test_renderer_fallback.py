"""A view stays usable without renderer plug-ins: the core's built-in "basic" renderer.

The run without them is a process of its own (OPENFLIPPER_DISABLE_PLUGINS
names every plug-in that registers a renderer); its image is compared with
the "shaded" renderer's of the same view in this process: the same
silhouette, pixel for pixel, and the same shading.
"""
from __future__ import annotations

import json

import numpy as np

import openflipper as of
from isolated import run_isolated

W, H = 160, 120


def test_without_renderer_plugins_a_snapshot_still_shows_the_mesh(data_dir, tmp_path):
    renderer_plugins = sorted(r["name"] for r in of.plugins.list() if "Renderer" in r["interfaces"])
    assert {"render_shaded", "render_classic", "render_splats"} <= set(renderer_plugins)
    mesh = data_dir / "meshes" / "bunny.off"
    out = tmp_path / "basic.npz"
    proc = run_isolated(f"""
        import json, logging
        import numpy as np
        import openflipper as of
        records = []
        class Keep(logging.Handler):
            def emit(self, record):
                records.append((record.levelname, record.getMessage()))
        logging.getLogger().addHandler(Keep())
        scene = of.Scene()
        scene.load({str(mesh)!r})
        v = scene.view({W}, {H})  # its renderer is "shaded", whose plug-in is not loaded
        v.view_all()
        img, depth = v.snapshot(depth=True)
        np.savez({str(out)!r}, img=img, depth=depth)
        print(json.dumps({{"renderers": of._core.renderer_names(), "records": records}}))
    """, env={"OPENFLIPPER_DISABLE_PLUGINS": ",".join(renderer_plugins)})
    report = json.loads(proc.stdout.strip().splitlines()[-1])
    assert report["renderers"] == ["basic"]
    warnings = [m for level, m in report["records"] if level == "WARNING" and "built-in 'basic' renderer" in m]
    assert len(warnings) == 1 and "unknown renderer 'shaded'" in warnings[0], report["records"]
    basic = np.load(out)

    scene = of.Scene()
    scene.load(mesh)
    v = scene.view(W, H)
    v.renderer = "shaded"
    v.view_all()
    img, depth = v.snapshot(depth=True)
    silhouette = depth < 1
    assert silhouette.sum() > 0.1 * W * H
    np.testing.assert_array_equal(basic["depth"] < 1, silhouette)
    assert np.abs(basic["img"].astype(int) - img.astype(int)).max() <= 1


def test_basic_is_offered_and_draws_like_shaded(scene, data_dir):
    scene.load(data_dir / "meshes" / "bunny.off")
    assert "basic" in of._core.renderer_names()
    v = scene.view(W, H)
    v.view_all()
    shaded = v.snapshot()
    v.renderer = "basic"
    assert np.abs(v.snapshot().astype(int) - shaded.astype(int)).max() <= 1
    assert of._core.refused_renderers() == {}  # llvmpipe's 4.5 runs every renderer shipped
