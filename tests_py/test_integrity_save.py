"""Saving never harms another file (issue 18): NUL in a path, planted symlinks, kept permissions, symlinked
targets, long names, concurrent saves and the OSError of each operating-system failure. Each written file is
read back and compared with the mesh's arrays."""
from __future__ import annotations

import errno
import os
import shutil
import stat
import subprocess
import sys
import tempfile
import textwrap

import numpy as np
import pytest

import openflipper as of
from integrity_meshes import grid_mesh
from isolated import run_isolated


@pytest.fixture
def mesh(scene):
    return scene.add(grid_mesh(5))


def read_points(path) -> np.ndarray:
    return np.array(of.Scene().load(path).points)


def test_a_path_with_a_nul_character_is_refused_and_writes_nothing(scene, mesh, tmp_path):
    (tmp_path / "a").write_bytes(b"precious")
    for path in (str(tmp_path / "a\0b.off"), os.fsencode(tmp_path / "a\0b.off")):
        with pytest.raises(ValueError, match="NUL"):
            scene.save(mesh, path)
    assert sorted(os.listdir(tmp_path)) == ["a"]
    assert (tmp_path / "a").read_bytes() == b"precious"


def test_a_symlink_planted_at_the_old_temporary_name_is_not_followed(scene, mesh, tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_bytes(b"precious")
    target = tmp_path / "out.off"
    os.symlink(victim, str(target) + ".of-tmp")
    scene.save(mesh, target)
    assert victim.read_bytes() == b"precious"
    assert not target.is_symlink() and target.is_file()
    np.testing.assert_array_equal(read_points(target), mesh.points)
    assert sorted(os.listdir(tmp_path)) == ["out.off", "out.off.of-tmp", "victim.txt"]  # no temporary left


def test_saving_over_a_file_keeps_its_permission_bits(scene, mesh, tmp_path):
    target = tmp_path / "private.off"
    target.write_bytes(b"old")
    os.chmod(target, 0o600)
    scene.save(mesh, target)
    assert stat.S_IMODE(os.stat(target).st_mode) == 0o600
    os.chmod(target, 0o640)
    scene.save(mesh, target, binary=False)
    assert stat.S_IMODE(os.stat(target).st_mode) == 0o640
    np.testing.assert_array_equal(read_points(target), mesh.points)


def test_a_new_file_gets_the_mode_the_umask_gives(scene, mesh, tmp_path):
    old = os.umask(0o027)
    try:
        scene.save(mesh, tmp_path / "new.off")
    finally:
        os.umask(old)
    assert stat.S_IMODE(os.stat(tmp_path / "new.off").st_mode) == 0o666 & ~0o027


def test_saving_through_a_symlink_writes_its_target_and_keeps_the_link(scene, mesh, tmp_path):
    (tmp_path / "real").mkdir()
    real = tmp_path / "real" / "mesh.off"
    real.write_bytes(b"old")
    link = tmp_path / "link.off"
    os.symlink(os.path.join("real", "mesh.off"), link)  # relative, resolved from the link's folder
    chain = tmp_path / "chain.off"
    os.symlink(link, chain)
    scene.save(mesh, chain)
    assert chain.is_symlink() and link.is_symlink()
    assert os.readlink(link) == os.path.join("real", "mesh.off")
    np.testing.assert_array_equal(read_points(real), mesh.points)
    assert sorted(os.listdir(tmp_path / "real")) == ["mesh.off"]


def test_a_dangling_symlink_is_written_through(scene, mesh, tmp_path):
    link = tmp_path / "link.off"
    os.symlink(tmp_path / "later.off", link)
    scene.save(mesh, link)
    assert link.is_symlink()
    np.testing.assert_array_equal(read_points(tmp_path / "later.off"), mesh.points)


@pytest.mark.parametrize("length", [249, 250, 254, 255])
def test_names_up_to_the_longest_the_file_system_takes_can_be_saved(scene, mesh, tmp_path, length):
    name = "n" * (length - len(".off")) + ".off"
    assert len(os.fsencode(name)) == length
    scene.save(mesh, tmp_path / name)
    assert os.listdir(tmp_path) == [name]
    np.testing.assert_array_equal(read_points(tmp_path / name), mesh.points)


def test_a_name_too_long_is_an_oserror_naming_the_target(scene, mesh, tmp_path):
    target = str(tmp_path / ("n" * 252 + ".off"))  # 256 bytes
    with pytest.raises(OSError) as e:
        scene.save(mesh, target)
    assert e.value.errno == errno.ENAMETOOLONG
    assert e.value.filename == target
    assert os.listdir(tmp_path) == []


def test_saving_onto_a_directory_says_so(scene, mesh, tmp_path):
    folder = tmp_path / "folder.off"
    folder.mkdir()
    with pytest.raises(IsADirectoryError, match="directory") as e:
        scene.save(mesh, folder)
    assert e.value.filename == str(folder)
    assert os.listdir(folder) == [] and sorted(os.listdir(tmp_path)) == ["folder.off"]


def test_a_missing_folder_is_a_file_not_found_error_naming_the_target(scene, mesh, tmp_path):
    target = str(tmp_path / "missing" / "out.off")
    with pytest.raises(FileNotFoundError) as e:
        scene.save(mesh, target)
    assert e.value.filename == target


def test_a_read_only_folder_or_file_is_a_permission_error_naming_the_target():
    """As an unprivileged user where the tests run as root (root may write anywhere): the child loads
    everything first, then gives up root. A writable sibling folder takes the same save, and refuses it
    once the file there is read-only (the rename alone would replace it)."""
    top = tempfile.mkdtemp()
    try:
        os.chmod(top, 0o755)
        folder, writable = os.path.join(top, "read-only"), os.path.join(top, "writable")
        os.mkdir(folder)
        os.mkdir(writable)
        with open(os.path.join(folder, "out.off"), "wb") as f:
            f.write(b"old")
        os.chmod(folder, 0o555)
        os.chmod(writable, 0o777)
        drop = "os.setgid(65534); os.setuid(65534)" if os.geteuid() == 0 else ""
        r = run_isolated(f"""
            import os
            import numpy as np
            import openflipper as of
            s = of.Scene()
            m = s.add(of.TriangleMesh.from_arrays(np.eye(3), np.array([[0, 1, 2]])))
            s.save(m, os.path.join({writable!r}, "first.off"))  # loads the file plug-ins
            {drop}
            s.save(m, os.path.join({writable!r}, "out.off"))
            os.chmod(os.path.join({writable!r}, "out.off"), 0o444)
            for target in (os.path.join({folder!r}, "out.off"), os.path.join({writable!r}, "out.off")):
                try:
                    s.save(m, target)
                except PermissionError as e:
                    print("PermissionError", e.errno, e.filename)
            """)
        assert r.stdout.split() == ["PermissionError", str(errno.EACCES), os.path.join(folder, "out.off"),
                                    "PermissionError", str(errno.EACCES), os.path.join(writable, "out.off")]
        with open(os.path.join(folder, "out.off"), "rb") as f:
            assert f.read() == b"old"
        assert os.listdir(folder) == ["out.off"]
        assert sorted(os.listdir(writable)) == ["first.off", "out.off"]
    finally:
        os.chmod(os.path.join(top, "read-only"), 0o755)
        shutil.rmtree(top)


def test_concurrent_saves_of_one_path_all_succeed_and_the_file_is_one_of_them_whole(tmp_path):
    target = tmp_path / "shared.off"
    code = textwrap.dedent(f"""
        import sys
        import openflipper as of
        sys.path.insert(0, {os.path.dirname(__file__)!r})
        from integrity_meshes import grid_mesh
        s = of.Scene()
        m = s.add(grid_mesh(int(sys.argv[1])))
        for _ in range(40):
            s.save(m, {str(target)!r})
        print("saved")
        """)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    procs = [subprocess.Popen([sys.executable, "-c", code, str(n)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=env) for n in (6, 9)]
    outs = [p.communicate(timeout=300) for p in procs]
    for p, (out, err) in zip(procs, outs):
        assert p.returncode == 0 and out.split() == ["saved"], err[-3000:]
    points = read_points(target)
    candidates = [grid_mesh(6).points, grid_mesh(9).points]
    assert any(points.shape == c.shape and np.array_equal(points, c) for c in candidates)
    assert os.listdir(tmp_path) == ["shared.off"]
