"""B-spline files: the JSON descriptions and Newell patch files of
../shared/data/nurbs, the native JSON format (exact round trip), geomdl's
JSON, and malformed input."""
from __future__ import annotations

import json

import numpy as np
import pytest

import openflipper as of

geomdl = pytest.importorskip("geomdl")
from geomdl import BSpline, exchange  # noqa: E402


def test_sibl_curves(scene, data_dir):
    c = scene.load(data_dir / "nurbs" / "Piegl_Fig3p1.json")
    assert isinstance(c, of.BSplineCurve) and c.degree == 3 and c.name == "Piegl_Fig3p1"
    P = np.array([[0, 0, 0], [0.6, 1.6, 0], [2.1, 1.9, 0], [3, 0, 0]])
    np.testing.assert_allclose(c.evaluate(0.5), (P[0] + 3 * P[1] + 3 * P[2] + P[3]) / 8, atol=1e-15)  # Bernstein at 1/2
    q = scene.load(data_dir / "nurbs" / "Cottrell_Fig2p20.json")
    assert q.degree == 2 and q.n_control_points == 8 and q.domain == (0.0, 5.0)
    np.testing.assert_allclose(q.evaluate(4.0), [5, 4, 0], atol=1e-15)  # the double knot at 4 meets control point 5
    assert q.info()["spans"] == 5


def test_sibl_surface_matches_geomdl(scene, data_dir):
    path = data_dir / "nurbs" / "Bingol_3D_surface.json"
    s = scene.load(path)
    assert isinstance(s, of.BSplineSurface) and s.degree == (3, 2) and s.control_net_shape == (4, 3)
    raw = json.loads(path.read_text())
    g = BSpline.Surface()
    g.degree_u, g.degree_v = raw["degree_t"], raw["degree_u"]
    g.ctrlpts_size_u, g.ctrlpts_size_v = 4, 3
    g.ctrlpts = [p for row in raw["coefficients"] for p in row]
    g.knotvector_u, g.knotvector_v = raw["knot_vector_t"], raw["knot_vector_u"]
    u = np.linspace(0, 1, 11)
    ref = np.array([[g.evaluate_single((a, b)) for b in u] for a in u])
    np.testing.assert_allclose(s.evaluate_grid(u, u), ref, atol=1e-12)


def test_native_json_round_trip_is_exact(scene, tmp_path):
    rng = np.random.default_rng(4)
    c = scene.add(of.BSplineCurve(degree=3, control_points=rng.normal(size=(7, 3)), weights=rng.uniform(0.1, 3, 7)))
    c.name = "curve one"
    s = scene.add(of.BSplineSurface(degree=(2, 3), control_points=rng.normal(size=(5, 5, 3)), knots=(
        [0, 0, 0, 1 / 3, np.pi / 5, 1, 1, 1], [-1, -1, -1, -1, 0.1, 2, 2, 2, 2])))
    s.name = "surface two"
    for obj in (c, s):
        path = tmp_path / f"{obj.type_name}.json"
        scene.save(obj, path)
        back = scene.load(path)
        assert type(back) is type(obj) and back.name == obj.name
        for name in ("knots", "control_points", "weights") if obj is c else ("knots_u", "knots_v", "control_points", "weights"):
            a, b = getattr(obj, name), getattr(back, name)
            if a is None:
                assert b is None
            else:
                assert np.asarray(a).tobytes() == np.asarray(b).tobytes(), name
    doc = json.loads((tmp_path / "BSplineCurve.json").read_text())
    assert doc["format"] == "openflipper.bspline" and doc["version"] == 1 and len(doc["weights"]) == 7


def test_native_json_with_several_objects_is_a_group(scene, tmp_path):
    curve = {"type": "BSplineCurve", "name": "a", "degree": 1, "knots": [0, 0, 1, 1], "control_points": [[0, 0, 0], [1, 0, 0]]}
    path = tmp_path / "two.json"
    path.write_text(json.dumps({"format": "openflipper.bspline", "version": 1, "objects": [curve, dict(curve, name="b")]}))
    g = scene.load(path)
    assert isinstance(g, of.Group)
    names = [scene.object(i).name for i in scene.children(g.id)]
    assert names == ["a", "b"]


def test_geomdl_json(scene, tmp_path):
    g = BSpline.Curve()
    g.degree = 2
    g.ctrlpts = [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 0, 2]]
    g.knotvector = [0, 0, 0, 0.4, 1, 1, 1]
    exchange.export_json(g, str(tmp_path / "g.json"))
    c = scene.load(tmp_path / "g.json")
    t = np.linspace(0, 1, 50)
    np.testing.assert_allclose(c.evaluate(t), g.evaluate_list(t.tolist()), atol=1e-13)


@pytest.mark.parametrize("text,where,what", [
    ('{"class": "curve", "degree_t": 2, "knot_vector_t": [0, 0, 0, 1, 1], "coefficients": [[0, 0], [1, 1], [2, 0]]}', "", "n + p + 1 = 6"),
    ('{"class": "curve", "degree_t": 2, "knot_vector_t": [0, 0, 0, 1, 1, 1], "coefficients": [[0, 0], [1], [2, 0]]}', "/coefficients/1", "2 or 3 coordinates"),
    ('{"class": "curve", "degree_t": 2.5, "knot_vector_t": [], "coefficients": []}', "/degree_t", "integer"),
    ('{"class": "curve", "degree_t": 2, "knot_vector_t": [0, 0, 0, 1, 0.5, 1], "coefficients": [[0, 0], [1, 1], [2, 0]]}', "", "non-decreasing"),
    ('{"class": "curve", "degree_t": 2, "knot_vector_t": [0, 0, 0, 1, 1, 1], "coefficients": [[0, 0], [1, 1], [2, 0]', "byte", "invalid JSON"),
    ('{"format": "openflipper.bspline", "version": 2}', "/version", "version 2"),
    ('{"format": "openflipper.bspline", "version": 1, "type": "BSplineCurve", "degree": 1, "knots": [0, 0, 1, 1], '
     '"control_points": [[0, 0, 0], [1, 0, 0]], "weights": [1, 0]}', "", "weights[1]"),
    ('[1, 2]', "", "top level"),
])
def test_malformed_json_is_refused_with_the_place(scene, tmp_path, text, where, what):
    path = tmp_path / "bad.json"
    path.write_text(text)
    with pytest.raises(of.FileFormatError) as err:
        scene.load(path)
    message = str(err.value)
    assert str(path) in message and what in message and where in message, message
    assert scene.ids() == []


def bernstein(t, k=0):
    """Cubic Bernstein polynomials (k = 0) or their derivatives (k = 1) at t, shape (len(t), 4)."""
    t = np.asarray(t)[:, None]
    i = np.arange(4)[None, :]
    binom = np.array([1, 3, 3, 1])[None, :]
    if k == 0:
        return binom * t**i * (1 - t) ** (3 - i)
    b2 = np.array([1, 2, 1])[None, :]
    j = np.arange(3)[None, :]
    B2 = b2 * t**j * (1 - t) ** (2 - j)
    return 3 * (np.pad(B2, ((0, 0), (1, 0))) - np.pad(B2, ((0, 0), (0, 1))))


def newell_patches(path):
    lines = [line for line in path.read_text().split("\n") if line.strip()]
    n = int(lines[0])
    patches = [[int(x) - 1 for x in line.split(",")] for line in lines[1 : n + 1]]
    verts = np.array([[float(x) for x in line.split(",")] for line in lines[n + 2 :]])
    return [verts[p].reshape(4, 4, 3) for p in patches]


def bezier_area(nets, order=12):
    """Sum of the patches' areas by Gauss-Legendre on |S_u x S_v| with Bernstein derivatives (independent of the library)."""
    x, w = np.polynomial.legendre.leggauss(order)
    t, w = (x + 1) / 2, w / 2
    B, dB = bernstein(t), bernstein(t, 1)
    total = 0.0
    for P in nets:
        Su = np.einsum("ai,bj,ijk->abk", dB, B, P)
        Sv = np.einsum("ai,bj,ijk->abk", B, dB, P)
        total += np.einsum("a,b,ab->", w, w, np.linalg.norm(np.cross(Su, Sv), axis=-1))
    return total


@pytest.mark.parametrize("name,patches", [("teapot", 32), ("teacup", 26), ("teaspoon", 16)])
def test_newell_patch_files(scene, data_dir, name, patches):
    path = data_dir / "nurbs" / name
    g = scene.load(path)
    assert isinstance(g, of.Group) and g.name == name
    kids = [scene.object(i) for i in scene.children(g.id)]
    assert len(kids) == patches and all(isinstance(k, of.BSplineSurface) and k.degree == (3, 3) for k in kids)
    nets = newell_patches(path)
    np.testing.assert_array_equal(np.asarray(kids[-1].control_points), nets[-1])
    u = np.linspace(0, 1, 7)
    B = bernstein(u)
    np.testing.assert_allclose(kids[5].evaluate_grid(u, u), np.einsum("ai,bj,ijk->abk", B, B, nets[5]), atol=1e-12)


def test_teapot_area_converges_as_density_grows(scene, data_dir):
    path = data_dir / "nurbs" / "teapot"
    g = scene.load(path)
    reference = bezier_area(newell_patches(path))
    errors = []
    for tol in (1e-1, 1e-2, 1e-3, 1e-4):
        mesh = scene.plugins.bspline.to_mesh(g, tolerance=tol)
        assert isinstance(mesh, of.TriangleMesh)
        errors.append(abs(mesh.info()["area"] - reference))
        scene.remove(mesh)
    assert errors[0] > errors[1] > errors[2] > errors[3], errors
    assert errors[-1] / reference < 1e-4, errors


def test_malformed_patch_files(scene, tmp_path):
    bad = tmp_path / "patches"
    bad.write_text("1\n" + ",".join(str(i) for i in range(1, 17)) + "\n3\n0,0,0\n1,0,0\n0,1,0\n")
    with pytest.raises(of.FileFormatError, match=r"line 2.*vertex 4; the file has 1\.\.3"):
        scene.load(bad)
    bad.write_text("1\n" + ",".join(str(i) for i in range(1, 17)) + "\n16\n0,0,0\n")
    with pytest.raises(of.FileFormatError, match=r"line 3: a vertex count 16 is not in 1\.\.1 \(what the file can hold\)"):
        scene.load(bad)
    bad.write_text("1\n" + ",".join(str(i) for i in range(1, 17)) + "\n3\n0,0,0\n1,0,0\n0,x,0\n")
    with pytest.raises(of.FileFormatError, match=r"line 6: expected a coordinate"):
        scene.load(bad)
    other = tmp_path / "README"
    other.write_text("not a patch file\n")
    with pytest.raises(of.FileFormatError, match="does not start like a Bezier patch file"):
        scene.load(other)
    assert scene.ids() == []
