"""Mesh files written from a description (vertices, faces) in every format
the readers take, for tests that need files other programs would write.
Each writer is a few lines of its format's specification, independent of
openflipper's writers."""
from __future__ import annotations

import struct
from pathlib import Path
from typing import Sequence

Vertices = Sequence[Sequence[float]]
Faces = Sequence[Sequence[int]]


def off_text(V: Vertices, F: Faces) -> str:
    lines = ["OFF", f"{len(V)} {len(F)} 0"]
    lines += [" ".join(repr(float(c)) for c in v) for v in V]
    lines += [" ".join(str(i) for i in [len(f), *f]) for f in F]
    return "\n".join(lines) + "\n"


def obj_text(V: Vertices, F: Faces) -> str:
    lines = ["# written by a test"]
    lines += ["v " + " ".join(repr(float(c)) for c in v) for v in V]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in F]
    return "\n".join(lines) + "\n"


def ply_header(fmt: str, n_vertices: int, F: Faces, extra: Sequence[str] = ()) -> str:
    count = "uchar" if max(map(len, F), default=0) < 256 else "int"
    return "\n".join(["ply", f"format {fmt} 1.0", *extra, f"element vertex {n_vertices}", "property float x",
                      "property float y", "property float z", f"element face {len(F)}",
                      f"property list {count} int vertex_indices", "end_header"]) + "\n"


def ply_ascii(V: Vertices, F: Faces, extra: Sequence[str] = ()) -> bytes:
    body = [" ".join(repr(float(c)) for c in v) for v in V] + [" ".join(str(i) for i in [len(f), *f]) for f in F]
    return (ply_header("ascii", len(V), F, extra) + "\n".join(body) + "\n").encode()


def ply_binary(V: Vertices, F: Faces, extra: Sequence[str] = ()) -> bytes:
    header = ply_header("binary_little_endian", len(V), F, extra)
    out = bytearray(header.encode())
    count = "B" if "list uchar" in header else "i"
    for v in V:
        out += struct.pack("<3f", *v)
    for f in F:
        out += struct.pack(f"<{count}{len(f)}i", len(f), *f)
    return bytes(out)


def stl_binary(V: Vertices, F: Faces) -> bytes:
    """Triangles only; every facet lists its corners' coordinates."""
    out = bytearray(b"binary STL written by a test".ljust(80, b" ") + struct.pack("<I", len(F)))
    for f in F:
        assert len(f) == 3
        out += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *V[i]) for i in f) + b"\0\0"
    return bytes(out)


def stl_ascii(V: Vertices, F: Faces) -> str:
    lines = ["solid test"]
    for f in F:
        lines += ["  facet normal 0 0 0", "    outer loop"]
        lines += ["      vertex " + " ".join(repr(float(c)) for c in V[i]) for i in f]
        lines += ["    endloop", "  endfacet"]
    return "\n".join(lines + ["endsolid test"]) + "\n"


def xyz_text(V: Vertices) -> str:
    return "".join(" ".join(repr(float(c)) for c in v) + "\n" for v in V)


WRITERS = {
    "off": lambda V, F: off_text(V, F).encode(),
    "obj": lambda V, F: obj_text(V, F).encode(),
    "ply": ply_ascii,
    "bin.ply": ply_binary,
}


def write(path: Path, data: bytes | str) -> Path:
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    return path


def tetrahedron(apex: int, others: Sequence[int]) -> list[list[int]]:
    """A closed, consistently oriented tetrahedron on four vertex indices."""
    a, b, c, d = apex, *others
    return [[a, c, b], [a, b, d], [a, d, c], [b, c, d]]
