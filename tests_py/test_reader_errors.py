"""Every refusal of a file is a FileFormatError whose message is text.

Files of every reader's format are written from a small mesh (mesh_files.py),
then mutated at random with fixed seeds (bytes replaced, many of them not
UTF-8, inserted or deleted): each load either succeeds or raises
FileFormatError naming the file, and every message (errors and the
warnings logged on the way) is valid, printable text."""
from __future__ import annotations

import logging
import random
import unicodedata

import numpy as np
import pytest

import openflipper as of
from mesh_files import obj_text, off_text, ply_ascii, ply_binary, stl_ascii, stl_binary, write, xyz_text

N = 4  # a grid of N x N quads
GRID_V = [(x / N, y / N, 0.25 * ((x * y) % 3)) for y in range(N + 1) for x in range(N + 1)]
GRID_Q = [[y * (N + 1) + x, y * (N + 1) + x + 1, (y + 1) * (N + 1) + x + 1, (y + 1) * (N + 1) + x]
          for y in range(N) for x in range(N)]
GRID_T = [t for q in GRID_Q for t in ([q[0], q[1], q[2]], [q[0], q[2], q[3]])]


def om_bytes(tmp_path) -> bytes:
    # OM is binary and halfedge-based: written by the OM writer from a mesh built here.
    scene = of.Scene()
    m = scene.add(of.TriangleMesh.from_arrays(np.array(GRID_V), np.array(GRID_T)))
    scene.save(m, tmp_path / "seed.om")
    return (tmp_path / "seed.om").read_bytes()


SEEDS = {
    "off": lambda _: off_text(GRID_V, GRID_Q).encode(),
    "obj": lambda _: obj_text(GRID_V, GRID_Q).encode(),
    "ascii.ply": lambda _: ply_ascii(GRID_V, GRID_Q),
    "binary.ply": lambda _: ply_binary(GRID_V, GRID_Q),
    "ascii.stl": lambda _: stl_ascii(GRID_V, GRID_T).encode(),
    "binary.stl": lambda _: stl_binary(GRID_V, GRID_T),
    "om": om_bytes,
    "xyz": lambda _: xyz_text(GRID_V).encode(),
}
ROUNDS = 150
# Bytes that steer parsers (digits, signs, separators, keywords' letters) and bytes that are not UTF-8.
STEERING = b"0123456789-+.eE \t\r\n#/fvlp\x00"
NOT_UTF8 = bytes(range(0x80, 0x100))


def mutate(data: bytes, rng: random.Random) -> bytes:
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        at = rng.randrange(len(b))
        kind = rng.randrange(3)
        byte = rng.choice(NOT_UTF8) if rng.random() < 0.5 else rng.choice(STEERING)
        if kind == 0:
            b[at] = byte
        elif kind == 1:
            b.insert(at, byte)
        else:
            del b[at:at + rng.randint(1, 8)]
    return bytes(b)


def assert_text(message: str) -> None:
    message.encode("utf-8")  # no lone surrogates
    controls = [c for c in message if unicodedata.category(c) in ("Cc", "Cs")]
    assert not controls, f"control characters {controls!r} in {message!r}"


@pytest.mark.parametrize("fmt", sorted(SEEDS))
def test_mutated_files_load_or_raise_file_format_error_with_text(tmp_path, caplog, fmt):
    original = SEEDS[fmt](tmp_path)
    of.Scene().load(write(tmp_path / f"seed.{fmt}", original))  # the seed itself loads
    outcomes = {"loaded": 0, "refused": 0}
    with caplog.at_level(logging.DEBUG, logger="openflipper"):
        for seed in range(ROUNDS):
            path = write(tmp_path / f"mutated_{seed}.{fmt}", mutate(original, random.Random(seed)))
            scene = of.Scene()
            try:
                obj = scene.load(path)
            except of.FileFormatError as e:
                outcomes["refused"] += 1
                assert str(path) in str(e), str(e)
                assert_text(str(e))
                continue
            outcomes["loaded"] += 1
            info = obj.info()  # builds a mesh that needs it; a point cloud answers directly
            if isinstance(obj, (of.TriangleMesh, of.PolyMesh)):
                assert info["vertices"] == obj.n_vertices == len(obj.points)
    for record in caplog.records:
        assert_text(record.getMessage())
    assert outcomes["refused"] > 0, outcomes  # the mutations do reach the checks


@pytest.mark.parametrize("fmt", ["ascii.ply", "binary.ply", "obj", "off", "ascii.stl"])
def test_bytes_that_are_not_utf8_are_escaped(tmp_path, fmt):
    # A keyword spoilt by a byte that is not UTF-8, where each reader quotes what it found.
    spoilt = {
        "ascii.ply": ply_ascii(GRID_V, GRID_Q).replace(b"format ascii", b"format \xdeascii"),
        "binary.ply": ply_binary(GRID_V, GRID_Q).replace(b"element face", b"\xdelement face"),
        "obj": obj_text(GRID_V, GRID_Q).encode().replace(b"\nf 1", b"\nf \xde1", 1),
        "off": off_text(GRID_V, GRID_Q).encode().replace(b"\n4 ", b"\n\xde4 ", 1),
        "ascii.stl": stl_ascii(GRID_V, GRID_T).encode().replace(b"vertex", b"vert\xdeex", 1),
    }[fmt]
    path = write(tmp_path / f"spoilt.{fmt}", spoilt)
    with pytest.raises(of.FileFormatError) as err:
        of.Scene().load(path)
    message = str(err.value)
    assert_text(message)
    assert str(path) in message
    if fmt in ("ascii.ply", "binary.ply"):  # the header quotes the bad word
        assert "\\xde" in message, message
