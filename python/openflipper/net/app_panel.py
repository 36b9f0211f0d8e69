"""The desktop app's Network panel, its Python side (as ``of.devices.app_panel`` is the
Devices panel's): what the panel shows (role, peers, filters, heard instances, status) and
what its controls do (start / stop, switch role, set a filter, accept work). A panel calls
these on the GUI thread; scripts and the app's console may too (``of.net.app_panel``)::

    from openflipper.net import app_panel as panel
    panel.start(serve="127.0.0.1:5899", keys="~/.openflipper/keys")   # the app's scene, pumped by its event loop
    panel.peer_rows(); panel.set_role("client"); panel.set_filter("bob", take="view"); panel.stop()

The scene is the app's (``of.app.scene``) inside the app, else ``of.default_scene()``;
every function takes ``scene=`` to name another. The network started here is processed
by the scene's event loop (``Network.pump``): in the app its GUI thread.
"""
from __future__ import annotations

from .messages import ROLES

_DEFAULT_KEYS = "~/.openflipper/keys"


def _scene(scene=None):
    if scene is not None:
        return scene
    from .. import app, default_scene

    return app.scene if app.running() else default_scene()


def network(scene=None):
    """The scene's running Network, or None."""
    return _scene(scene).network.active


def _running(scene=None):
    net = network(scene)
    if net is None:
        raise RuntimeError("the network is not started (Start, or network_panel.start(...))")
    return net


def start(serve: str | None = "127.0.0.1:0", connect=(), role: str = "both", keys: str = _DEFAULT_KEYS,
          name: str | None = None, accept_work: bool = False, discovery: bool = False, scene=None, **options):
    """Starts the scene's network (as the panel's Start does); returns it. `serve` None: dial only.
    Other options go to scene.network.start (beacon_port, heartbeat_s, ...)."""
    import os

    if role not in ROLES:
        raise ValueError(f"role must be one of {', '.join(ROLES)}, got {role!r}")
    connect = [c for c in ([connect] if isinstance(connect, str) else connect) if c]
    kw = {"role": role, "bind": serve or None, "connect": connect, "keys": os.path.expanduser(keys),
          "accept_work": accept_work}
    if name:
        kw["name"] = name
    if discovery:
        kw["discovery"] = True
    net = _scene(scene).network.start(**kw, **options)
    net.pump()
    return net


def stop(scene=None) -> None:
    net = network(scene)
    if net is not None:
        net.stop()


def running(scene=None) -> bool:
    return network(scene) is not None


def role(scene=None) -> str:
    net = network(scene)
    return net.role if net is not None else ""


def set_role(value: str, scene=None) -> None:
    """The role switch (takes effect at once; the peers hear it with the next heartbeat)."""
    _running(scene).role = value


def set_accept_work(value: bool, scene=None) -> None:
    _running(scene).accept_work = bool(value)


def connect(address: str, scene=None) -> None:
    _running(scene).connect(address)


def set_filter(peer: str = "*", send: str | None = None, take: str | None = None, scene=None) -> str:
    """A filter row: which message kinds go to / come from `peer` (patterns as Network.filter); returns it as text."""
    flt = _running(scene).filter(peer or "*", send=send or None, take=take or None)
    return repr(flt)


def clear_filter(peer: str, scene=None) -> None:
    _running(scene).filters.clear(peer)


def peer_rows(scene=None) -> list[tuple[str, str, str, str, str, str]]:
    """(name, role, direction, endpoint, key fingerprint, filter) per connected peer."""
    net = network(scene)
    if net is None:
        return []
    return [(p.name, p.role, p.direction, p.endpoint, p.fingerprint, repr(p.filter)) for p in net.peers]


def filter_rows(scene=None) -> list[tuple[str, str, str]]:
    """(peer pattern, send, take) per filter set."""
    net = network(scene)
    if net is None:
        return []
    return [(peer, " ".join(flt.send), " ".join(flt.take)) for peer, flt in net.filters.items().items()]


def heard_rows(scene=None) -> list[tuple[str, str, str, bool]]:
    """(name, endpoint, key fingerprint, connected) per instance discovery heard."""
    net = network(scene)
    if net is None:
        return []
    connected = {p.instance for p in net.peers}
    return [(h.name, h.endpoint, h.fingerprint, h.instance in connected) for h in net.heard]


def connect_heard(index: int, scene=None) -> None:
    """Dials the index-th heard instance (its key must be trusted)."""
    net = _running(scene)
    net.connect(net.heard[index])


def status(scene=None) -> str:
    net = network(scene)
    if net is None:
        return "stopped"
    where = ", ".join(net.addresses) or "not listening"
    work = ", accepts work" if net.accept_work else ""
    refused = sum(net.refused.values())
    return (f"{net.name} ({net.keys.fingerprint}): {net.role} on {where}, {len(net.peers)} peers{work}"
            + (f", {refused} commands refused" if refused else ""))
