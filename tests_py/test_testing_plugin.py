"""The pytest plug-in end to end: a user's suite run with and without --of-accept."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import openflipper as of

USER_TEST = """
import numpy as np
from openflipper.testing import assert_image_matches

def test_render():
    img = np.zeros((32, 48, 4), np.uint8)
    img[..., 3] = 255
    img[8:24, 8:40, {channel}] = 200
    assert_image_matches(img, "cases/box")
"""


@pytest.fixture
def suite(pytester):
    pytester.makeini("[pytest]\nof_reference_dir = refs\nof_results_dir = out\n")

    def write(channel: int):
        pytester.makepyfile(test_user=USER_TEST.format(channel=channel))

    return write


def _run(pytester, *args):
    return pytester.runpytest_subprocess("-p", "no:cacheprovider", *args)


def test_accept_then_match_then_mismatch_then_pool_of_two(pytester, suite):
    refs = pytester.path / "refs" / "cases" / "box"
    suite(channel=0)
    first = _run(pytester)
    first.assert_outcomes(failed=1)
    first.stdout.fnmatch_lines(["*no reference image for 'cases/box'*", "*actual: *out/test_render/cases/box/actual.png*",
                                "*--of-accept*"])
    assert not refs.exists()

    _run(pytester, "--of-accept").assert_outcomes(passed=1)
    assert [p.name for p in refs.glob("*.png")] == ["0.png"]
    _run(pytester).assert_outcomes(passed=1)

    suite(channel=1)  # the box turns green: pixels, brightness and histogram all differ
    bad = _run(pytester)
    bad.assert_outcomes(failed=1)
    bad.stdout.fnmatch_lines(["*matches none of the 1 reference(s)*closest: 0.png*",
                              "*pixels differing by more than 16 (fraction): * FAILED*",
                              "*mean brightness difference: * FAILED*",
                              "*actual: *out/test_render/cases/box/actual.png*",
                              "*expected: *out/test_render/cases/box/expected.png*",
                              "*diff: *out/test_render/cases/box/diff.png*"])
    for kind in ("actual", "expected", "diff"):
        assert (pytester.path / "out" / "test_render" / "cases" / "box" / f"{kind}.png").is_file()

    accepted = _run(pytester, "--of-accept")
    accepted.assert_outcomes(passed=1)
    accepted.stdout.fnmatch_lines(["*openflipper: accepted reference images*", "*refs/cases/box/1.png"])
    assert sorted(p.name for p in refs.glob("*.png")) == ["0.png", "1.png"]
    suite(channel=0)
    _run(pytester).assert_outcomes(passed=1)  # the red one is still in the pool


def test_replace_references_leaves_one(pytester, suite):
    refs = pytester.path / "refs" / "cases" / "box"
    suite(channel=0)
    _run(pytester, "--of-accept").assert_outcomes(passed=1)
    suite(channel=2)
    _run(pytester, "--of-accept").assert_outcomes(passed=1)
    assert len(list(refs.glob("*.png"))) == 2
    _run(pytester, "--of-replace-references").assert_outcomes(passed=1)
    assert [p.name for p in refs.glob("*.png")] == ["0.png"]
    assert of.read_png(str(refs / "0.png"))[16, 16, 2] == 200
    suite(channel=0)
    _run(pytester).assert_outcomes(failed=1)
    result = _run(pytester, "--of-accept", "--of-replace-references")
    assert result.ret != 0
    result.stderr.fnmatch_lines(["*--of-accept and --of-replace-references exclude each other*"])


def test_fixtures(pytester, data_dir):
    pytester.makepyfile(test_fixtures="""
import numpy as np
import openflipper as of

def test_scene_view_data(of_scene, of_view, of_data_dir, of_reference_pool):
    assert isinstance(of_scene, of.Scene) and of_scene.objects == []
    assert (of_data_dir / "meshes").is_dir()
    of_scene.load(of.sample_path())
    of_view.view_all()
    img = of_view.snapshot()
    assert img.shape == (256, 256, 4) and img.dtype == np.uint8
    assert np.any(img != img[0, 0])
    assert of_reference_pool.root.name == "references"
""")
    _run(pytester, f"--of-data-dir={data_dir}").assert_outcomes(passed=1)
    missing = _run(pytester, "--of-data-dir=/nonexistent/data")
    missing.assert_outcomes(errors=1)
    missing.stdout.fnmatch_lines(["*the data folder /nonexistent/data does not exist*"])


def test_a_spaced_folder_option_never_sends_results_outside(pytester, tmp_path_factory):
    """`--of-data-dir DIR` (a space, no ini file): pytest counts DIR among the test paths and moves its rootdir
    up to their common ancestor; our results still go below the working directory, and a warning says why
    pytest's rootdir moved."""
    data = tmp_path_factory.mktemp("data")  # beside the test folder: the rootdir becomes their parent
    pytester.makepyfile(test_user=USER_TEST.format(channel=0))  # no reference yet: fails, writes its images
    result = _run(pytester, "--of-data-dir", str(data))
    result.assert_outcomes(failed=1)
    actual = pytester.path / "test-results" / "test_render" / "cases" / "box" / "actual.png"
    assert actual.is_file()
    result.stdout.fnmatch_lines([f"*actual: {actual}*"])
    above = Path(os.path.commonpath([pytester.path, data]))
    assert above != pytester.path and not (above / "test-results").exists()
    result.stdout.fnmatch_lines(["*pytest chose the rootdir*read*as test paths*--of-...-dir=DIR*"])


def test_folders_come_from_the_ini_file_or_the_working_directory(pytester, monkeypatch):
    """An ini key is relative to the ini file's folder, a command-line folder to the working directory, from
    wherever pytest runs."""
    pytester.makeini("[pytest]\nof_results_dir = out\n")
    pytester.makepyfile(test_user=USER_TEST.format(channel=0))
    sub = pytester.mkdir("sub")
    monkeypatch.chdir(sub)
    _run(pytester, str(pytester.path / "test_user.py")).assert_outcomes(failed=1)
    assert (pytester.path / "out" / "test_render" / "cases" / "box" / "actual.png").is_file()
    assert not (sub / "out").exists()
    _run(pytester, str(pytester.path / "test_user.py"), "--of-results-dir", "mine").assert_outcomes(failed=1)
    assert (sub / "mine" / "test_render" / "cases" / "box" / "actual.png").is_file()
