"""OBJ and OFF files big enough that the readers parse them in several
parallel runs of lines (64 KiB at least each): the points and faces must
equal a plain Python reading of the same text (random grids: relative
indices reaching into earlier runs, triangles and quads, comments, blank and
group lines, CRLF), and an error must name its line wherever the cuts fall."""
from __future__ import annotations

import random
import re

import numpy as np
import pytest

import openflipper as of


def grid_obj(seed: int, w: int = 90, h: int = 250) -> str:
    """A w x h grid written row by row (a row's vertices, then the faces to
    the row before), each face with absolute or relative indices at random."""
    rng = random.Random(seed)
    eol = "\r\n" if seed % 2 else "\n"
    lines: list[str] = ["# a grid"]
    n = 0
    for j in range(h):
        if rng.random() < 0.2:
            lines.append(rng.choice(["", "# row", "g row", "s off", "o grid", "   "]))
        for i in range(w):
            x, y, z = (rng.uniform(-1, 1) for _ in range(3))
            lines.append(rng.choice(["v", "v", "v", " v", "v\t"]) + f" {x:.{rng.randint(1, 12)}f} {y!r} {z:.6e}"
                         + (" # c" if rng.random() < 0.02 else ""))
            n += 1
        if j == 0:
            continue

        def ref(v: int) -> str:
            return str(v + 1) if rng.random() < 0.5 else str(v - n)  # -1 is the last vertex so far

        for i in range(w - 1):
            a, b, c, d = (j - 1) * w + i, (j - 1) * w + i + 1, j * w + i + 1, j * w + i
            if rng.random() < 0.3:
                lines.append(f"f {ref(a)} {ref(b)} {ref(c)} {ref(d)}")
            else:
                lines.append(f"f {ref(a)} {ref(b)} {ref(c)}")
                lines.append(f"f  {ref(a)}\t{ref(c)} {ref(d)}")
    return eol.join(lines) + eol


def read_obj_reference(text: str) -> tuple[np.ndarray, list[list[int]]]:
    """Points and faces of an OBJ text, read line by line in Python."""
    points: list[list[float]] = []
    faces: list[list[int]] = []
    for line in text.splitlines():
        words = line.split("#")[0].split()
        if not words:
            continue
        if words[0] == "v":
            points.append([float(t) for t in words[1:4]])
        elif words[0] == "f":
            idx = [int(t.split("/")[0]) for t in words[1:]]
            face = [i - 1 if i > 0 else len(points) + i for i in idx]
            if len(face) >= 3:
                faces.append(face)
    return np.array(points), faces


def grid_off(seed: int, w: int = 90, h: int = 250) -> str:
    rng = random.Random(seed)
    eol = "\r\n" if seed % 2 else "\n"
    faces = []
    for j in range(1, h):
        for i in range(w - 1):
            a, b, c, d = (j - 1) * w + i, (j - 1) * w + i + 1, j * w + i + 1, j * w + i
            faces += [[a, b, c, d]] if rng.random() < 0.3 else [[a, b, c], [a, c, d]]
    lines = ["OFF", "# a grid", f"{w * h} {len(faces)} 0"]
    for _ in range(w * h):
        if rng.random() < 0.01:
            lines.append(rng.choice(["", "# comment", "  "]))
        lines.append(" ".join(f"{rng.uniform(-1, 1):.{rng.randint(1, 12)}f}" for _ in range(3)))
    lines += [" ".join(map(str, [len(f)] + f)) for f in faces]
    return eol.join(lines) + eol


def read_off_reference(text: str) -> tuple[np.ndarray, list[list[int]]]:
    """Points and faces of an OFF text (one record per line), in Python."""
    records = [r for r in (line.split("#")[0].split() for line in text.splitlines()) if r]
    nv, nf = int(records[1][0]), int(records[1][1])
    points = np.array([[float(t) for t in r[:3]] for r in records[2:2 + nv]])
    faces = [[int(t) for t in r[1:1 + int(r[0])]] for r in records[2 + nv:2 + nv + nf]]
    return points, faces


def faces_of(m) -> list[list[int]]:
    idx = np.asarray(m.face_indices)
    if isinstance(m, of.PolyMesh):
        off = np.asarray(m.face_offsets)
        return [idx[off[k]:off[k + 1]].tolist() for k in range(len(off) - 1)]
    return idx.reshape(-1, 3).tolist()


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize("fmt", ["obj", "off"])
def test_parallel_runs_read_what_python_reads(tmp_path, fmt, seed):
    text = (grid_obj if fmt == "obj" else grid_off)(seed)
    assert len(text) > 1 << 20, "too small to be cut into several runs"
    path = tmp_path / f"grid.{fmt}"
    path.write_bytes(text.encode())
    points, faces = (read_obj_reference if fmt == "obj" else read_off_reference)(text)
    m = of.Scene().load(path)
    assert isinstance(m, of.PolyMesh)
    assert m.n_faces == len(faces)
    assert np.array_equal(np.asarray(m.points), points)
    assert faces_of(m) == faces


def error_line(path) -> int:
    with pytest.raises(of.FileFormatError) as e:
        of.Scene().load(path)
    found = re.search(r":line (\d+): ", str(e.value))
    assert found, str(e.value)
    return int(found[1])


@pytest.mark.parametrize("fmt", ["obj", "off"])
def test_errors_name_their_line_at_every_cut(tmp_path, fmt):
    text = (grid_obj if fmt == "obj" else grid_off)(3, w=60, h=160)
    assert len(text) > 1 << 19
    starts = [0] + [m.end() for m in re.finditer("\n", text)][:-1]
    path = tmp_path / f"bad.{fmt}"
    checked = 0
    # The first line of each run and the last of the run before, for 2 to 8 runs.
    for k in range(2, 9):
        for c in range(1, k):
            cut = next(s for s in starts if s >= len(text) * c // k)
            for line in {starts.index(cut), starts.index(cut) - 1}:
                s = starts[line]
                rec = text[s:text.index("\n", s)]
                first = rec.lstrip()[:1]
                if fmt == "obj" and first not in ("v", "f"):
                    continue
                if fmt == "off" and (line < 3 or first in ("", "#")):
                    continue
                # a letter where the record's numbers start, the same number of bytes
                at = s + (len(rec) - len(rec.lstrip())) + (2 if fmt == "obj" else 0)
                if fmt == "obj" and text[at] in " \t":
                    at += 1
                path.write_bytes((text[:at] + "x" + text[at + 1:]).encode())
                assert error_line(path) == line + 1, rec
                checked += 1
    assert checked >= 20
