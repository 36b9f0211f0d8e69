"""Volume meshes on the command recorder: a session with loaded volume
meshes, cuts, quality colors, undo and redo, writes through every writable
view (points, selection masks, cell colors, properties), property edits and
removals replays bit for bit from its commands, their JSON and the script
log's lines; the replay records the same log."""
from __future__ import annotations

import json

import numpy as np
import pytest

import openflipper as of

ENTITIES = ("vertices", "edges", "halfedges", "faces", "halffaces", "cells", "mesh", "surface_elements")


def volume_state(vm) -> dict:
    """Everything a volume mesh holds, as bytes (numpy reads it through the views)."""
    d = {"type": vm.type_name, "name": vm.name, "points": vm.points.tobytes(), "cut_plane": vm.cut_plane,
         "cut_sides": vm.cut_sides().tobytes(), "colored_by": vm.colored_by,
         "cell_colors": None if vm.cell_colors is None else vm.cell_colors.tobytes(),
         "cell_offsets": vm.cell_offsets.tobytes(), "cell_halffaces": vm.cell_halffaces.tobytes(),
         "face_vertices": vm.face_vertices.tobytes(), "edges": vm.edges.tobytes()}
    if isinstance(vm, (of.TetrahedralMesh, of.HexahedralMesh)):
        d["cells"] = vm.cells.tobytes()
    for part in ("vertices", "edges", "faces", "cells"):
        d["selection." + part] = np.asarray(getattr(vm.selection, part)).tobytes()
    for entity in ENTITIES:
        for name, view in getattr(vm.properties, entity).items():
            d[f"property.{entity}.{name}"] = (view.dtype.str, view.shape, view.tobytes())
    return d


def scene_state(scene) -> dict:
    out = {}
    for o in scene.objects:
        if isinstance(o, of.VolumeMesh):
            out[o.id] = volume_state(o)
        else:
            out[o.id] = {"type": o.type_name, "points": np.asarray(o.points).tobytes(),
                         "faces": np.asarray(o.face_indices).tobytes()}
    return out


def replayed(source) -> of.Scene:
    s = of.Scene()
    s.replay(source)
    return s


@pytest.fixture(scope="module")
def session(of_data_dir):
    s = of.Scene()
    vol = of_data_dir / "volume"
    bunny = s.load(vol / "bunny_tet.mesh")
    center = bunny.points.mean(axis=0)
    s.plugins.volume.cut(bunny, plane=(tuple(center), (1.0, 0.0, 0.0)))
    s.plugins.volume.color_by_quality(bunny)
    s.undo(bunny)  # the colors
    s.undo(bunny)  # the cut
    s.redo(bunny)  # the cut again
    s.plugins.volume.color_by_quality(bunny, measure="min_dihedral")
    bunny.points[3] += (1e-3, 2.0 / 3.0, -1.0 / 7.0)  # a write through the view, announced
    bunny.update(of.Update.GEOMETRY)
    bunny.selection.cells[::7] = True  # unannounced: recorded before the next command
    bunny.cell_colors[0] = (1.0, 0.0, 0.5, 1.0)
    s.plugins.volume.boundary(bunny)
    bunny.selection.faces = np.arange(bunny.n_faces) % 5 == 0  # an assigned mask
    bunny.properties.cells["weight"] = np.linspace(0, 1, bunny.n_cells)
    bunny.properties.cells["weight"][2] = np.pi  # a write through a property view
    bunny.properties.vertices["tag"] = np.arange(bunny.n_vertices, dtype=np.int32) % 3

    cube = s.load(vol / "Cube_with_props.ovm")  # faces given, properties from the file
    props = {e: list(getattr(cube.properties, e).keys()) for e in ENTITIES}
    entity, name = next((e, n[0]) for e, n in props.items() if n)
    del getattr(cube.properties, entity)[name]
    s.undo(cube)  # the property is back
    del getattr(cube.properties, entity)[name]
    cube.set_points(cube.points * 2.0)
    cube.selection.edges[1] = True

    hexes = s.load(vol / "hexahexa_2x2x2.mesh")
    s.plugins.volume.cut(hexes, plane=((0.5, 0.5, 0.5), (0.0, 0.0, 1.0)))
    s.plugins.volume.color_by_quality(hexes)
    s.plugins.volume.cut(hexes, plane=None)
    s.undo(hexes)
    s.plugins.volume.clear_colors(hexes)
    s.undo(hexes)
    s.redo(hexes)
    return s


def test_a_volume_session_replays_bit_for_bit(session):
    expected = scene_state(session)
    assert len(expected) == 4  # three volume meshes and the boundary
    commands = session.commands()
    assert scene_state(replayed(commands)) == expected
    as_json = json.loads(json.dumps([c.to_json() for c in commands]))
    assert scene_state(replayed(as_json)) == expected
    lines = session.script_log()
    assert len(lines) == len(commands)
    again = replayed(lines)
    assert scene_state(again) == expected
    assert again.script_log() == lines


def test_every_volume_change_is_one_command(session):
    commands = session.commands()
    writes = {c.params["name"] for c in commands if c.op == "write"}
    assert {"points", "selection.cells", "cell_colors", "property.cells.weight", "selection.edges"} <= writes
    set_arrays = {c.params["name"] for c in commands if c.op == "set_array"}
    assert {"selection.faces", "property.cells.weight", "property.vertices.tag", "points"} <= set_arrays
    labels = [c.label for c in commands if c.op == "call"]
    assert labels.count("volume.remove_property") == 2 and labels.count("volume.cut") == 3
    assert [c.op for c in commands].count("undo") == 5


def test_the_state_the_log_reaches_is_the_live_one(session):
    bunny, cube = session.objects[0], session.objects[2]
    assert bunny.colored_by == "quality:min_dihedral" and bunny.cut_plane is not None
    assert tuple(bunny.cell_colors[0]) == (1.0, 0.0, 0.5, 1.0)
    assert bunny.properties.cells["weight"][2] == np.pi
    hexes = session.objects[3]
    assert hexes.cell_colors is None and hexes.cut_plane is not None  # clear_colors redone, cut=None undone
    assert cube.points.max() == 2.0 and cube.selection.edges[1]


def test_remove_property_is_undoable_and_refuses_unknown_names(of_data_dir):
    s = of.Scene()
    cube = s.load(of_data_dir / "volume" / "Cube_with_props.ovm")
    entity = next(e for e in ENTITIES if len(getattr(cube.properties, e)))
    name = next(iter(getattr(cube.properties, entity)))
    before = getattr(cube.properties, entity)[name].copy()
    del getattr(cube.properties, entity)[name]
    assert name not in getattr(cube.properties, entity)
    s.undo(cube)
    np.testing.assert_array_equal(getattr(cube.properties, entity)[name], before)
    with pytest.raises(KeyError, match="no cells property 'nope'"):
        del cube.properties.cells["nope"]
    with pytest.raises(ValueError, match="no cells property 'nope'"):
        s.plugins.volume.remove_property(cube, entity="cells", property="nope")


def test_a_property_of_the_wrong_length_is_refused_and_not_recorded(of_data_dir):
    s = of.Scene()
    vm = s.load(of_data_dir / "volume" / "hexahexa_2x2x2.mesh")
    n = len(s.commands())
    with pytest.raises(ValueError, match=f"cells property needs {vm.n_cells} rows"):
        vm.properties.cells["bad"] = np.zeros(vm.n_cells + 1)
    assert len(s.commands()) == n and "bad" not in vm.properties.cells
