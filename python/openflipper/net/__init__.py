"""Synchronized instances on ZeroMQ: CURVE-authenticated links, view sync, discovery.

    import openflipper as of
    net = scene.network.start(role="both", bind=5899, keys="~/.openflipper/keys")
    net.share_view(view)
    net.process_events()
    results = scene.network.map("smoother.smooth", meshes, iterations=5)   # on peers that accept work

Modules: keys (key pairs, trust file), messages (the wire format and its
limits), transport (sockets and peers on an I/O thread), network (roles,
filters, process_events, pump), commands (recorded commands to and from peers),
work (scene.network.map: work on the peers that accept it), view_sync,
discovery, stable_ids, app_panel (what the app's Network panel shows and does).
"""
from __future__ import annotations

from .discovery import BEACON_ADDRESS, BEACON_PORT, Discovery, Heard, discover
from .filters import Filter
from .keys import Keys, KeyFileError, fingerprint
from .messages import MAX_HEADER_BYTES, MAX_MESSAGE_BYTES, Message, MessageError, register_kind
from .network import Network, PeerInfo
from .stable_ids import StableIds
from .work import MapResult


class SceneNetwork:
    """``scene.network``: starts this scene's network and names its objects across instances."""

    def __init__(self, scene):
        self._scene = scene
        self.active: Network | None = None
        self.ids = StableIds(scene)

    def start(self, role: str = "both", bind=None, connect=(), keys=None, **options) -> Network:
        """Starts the network (see Network); one per scene at a time."""
        if self.active is not None:
            raise RuntimeError(f"{self.active!r} is running; stop it first")
        self.active = Network(self._scene, role=role, bind=bind, connect=connect, keys=keys, **options)
        return self.active

    def map(self, function, objects, *, local: bool = True, window: int = 2, timeout: float | None = None,
            **params):
        """Runs a registered function on each object: on the peers that accept work when the
        network runs (Network.map), here otherwise. One MapResult per object."""
        if self.active is not None:
            return self.active.map(function, objects, local=local, window=window, timeout=timeout, **params)
        from .work import map_locally

        return map_locally(self._scene, function, objects, **params)

    def __repr__(self) -> str:
        return f"<scene.network {self.active!r}>" if self.active else "<scene.network (not started)>"


def scene_network(scene) -> SceneNetwork:
    access = scene.__dict__.get("_network_access")
    if access is None:
        access = scene.__dict__["_network_access"] = SceneNetwork(scene)
    return access


__all__ = ["BEACON_ADDRESS", "BEACON_PORT", "Discovery", "Filter", "Heard", "KeyFileError", "Keys", "MAX_HEADER_BYTES",
           "MAX_MESSAGE_BYTES", "MapResult", "Message", "MessageError", "Network", "PeerInfo", "SceneNetwork", "StableIds",
           "discover", "fingerprint", "register_kind", "scene_network"]
