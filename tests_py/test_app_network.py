"""The Network panel of the desktop app (under its own Xvfb, as tests_py/test_app.py): its Start
button starts the app scene's network from the fields (address, keys, role), a client instance
that dials it shows up in its peers table, a load in the app reaches the client through the
panel's network (pumped by the app's event loop), and Stop ends it."""
from __future__ import annotations

import pytest

from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

DRIVE = r"""
import socket, tempfile, time
from openflipper.net import Keys

tmp = tempfile.mkdtemp()
keys = Keys.create(tmp, "app")
s = socket.socket(); s.bind(("127.0.0.1", 0)); port = s.getsockname()[1]; s.close()
out["before"] = app.test.network_panel()
app.test.network_start(f"127.0.0.1:{port}", keys=tmp, role="server")
out["started"] = app.test.network_panel()
other = of.Scene()
client = other.network.start(role="client", connect=[f"tcp://127.0.0.1:{port}"], keys=keys, name="visitor")
deadline = time.monotonic() + 30
while time.monotonic() < deadline and not any(r[0] == "visitor" for r in app.test.network_panel()["peers"]):
    app.process_events(0.05)
    client.process_events(0.01)
out["with_peer"] = app.test.network_panel()
mesh = app.scene.load(of.sample_path())
deadline = time.monotonic() + 30
while time.monotonic() < deadline and not other.objects:
    app.process_events(0.05)
    client.process_events(0.01)
got = other.objects
out["client_points_equal"] = len(got) == 1 and np.array_equal(np.asarray(got[0].points), np.asarray(mesh.points))
client.stop()
app.test.network_stop()
out["stopped"] = app.test.network_panel()
out["errors"] = app.window.log_records(40)
"""


@pytest.fixture(scope="module")
def network_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_network")
    return run_app_script(display, tmp, [], DRIVE)


def test_start_from_the_panel_lists_a_dialling_peer_and_sends_it_the_scene(network_run):
    r = network_run
    assert r["before"]["status"] == "stopped" and r["before"]["peers"] == []
    assert "server on tcp://127.0.0.1:" in r["started"]["status"], r["started"]
    assert r["started"]["role"] == "server"
    peers = {row[0]: row for row in r["with_peer"]["peers"]}
    assert "visitor" in peers and peers["visitor"][1] == "client", r["with_peer"]
    assert "1 peers" in r["with_peer"]["status"]
    assert r["client_points_equal"]


def test_stop_from_the_panel_ends_the_network(network_run):
    assert network_run["stopped"]["status"] == "stopped" and network_run["stopped"]["peers"] == []
    assert not [e for e in network_run["errors"] if "network" in str(e).lower()], network_run["errors"]
