"""View synchronization: a view's camera streamed to peers, peers' cameras followed or shown.

    shared = net.share_view(view, send=True, follow=True, show_peers=True, max_rate=60)

The camera is compared with the last state sent each time the network
processes its events; a change goes out at most `max_rate` times a second
(changes in between coalesce into the newest state). An update the network's
I/O thread has not sent yet when a newer one comes is replaced by it
(Transport.send's `latest`): a burst faster than the link conflates, and
the newest state always arrives. A state that found no peer to go to
(none connected or ready yet, or this instance a client) is not taken as
sent: it goes out once one is there. A view that follows
takes a peer's camera as its own (the state it then has is not echoed
back); `send=False` or `follow=False` make the link one-way. With
`show_peers`, each peer's camera is drawn in this view as a named frustum
(``"<peer name>:<its view>"``, see ``view.overlays``).
"""
from __future__ import annotations

import logging

from .. import _core
from .transport import Peer, log


def camera_state(camera) -> dict:
    """The JSON body of a "view" message for a camera (view.camera or _core.Camera), label excepted."""
    ortho = bool(camera.is_orthographic)
    proj = camera.projection_matrix
    return {"eye": list(camera.eye), "center": list(camera.center), "up": list(camera.up),
            "fovy_deg": float(camera.fovy_deg), "near": float(camera.near), "far": float(camera.far),
            "orthographic": ortho, "ortho_half_height": float(1.0 / proj[1, 1]) if ortho else 1.0,
            "width": int(camera.width), "height": int(camera.height)}


def apply_state(camera, state: dict, viewport: bool = False) -> None:
    """Gives camera the state's placement and projection (and its pixel size when viewport)."""
    camera.look_at(state["eye"], state["center"], state["up"])
    camera.perspective(state["fovy_deg"])
    if viewport:
        camera.set_viewport(state["width"], state["height"])
    if state["orthographic"]:
        camera.orthographic()
        current = 1.0 / camera.projection_matrix[1, 1]
        camera.zoom(current / state["ortho_half_height"])
    camera.set_near_far(state["near"], state["far"])


def remote_camera(state: dict) -> _core.Camera:
    """A camera standing for a peer's view (its own pixel size, so its frustum has its aspect)."""
    cam = _core.Camera()
    apply_state(cam, state, viewport=True)
    return cam


class SharedView:
    """One local view taking part in view synchronization."""

    def __init__(self, net, view, label: str, send: bool, follow: bool, show_peers: bool, max_rate: float,
                 color=(0.0, 0.8, 0.9, 1.0)):
        if max_rate <= 0:
            raise ValueError(f"max_rate must be positive (updates per second), got {max_rate}")
        self.net, self.view, self.label = net, view, label
        self.send, self.follow, self.show_peers = send, follow, show_peers
        self.max_rate, self.color = float(max_rate), tuple(color)
        self.sent = self.received = self.followed = 0
        self._last: dict | None = None
        self._last_time = -1e300
        self._frustums: dict[str, str] = {}  # overlay name -> peer instance
        self.remote_views: dict[str, dict] = {}  # "<peer name>:<its view>" -> its last camera state

    def tick(self, now: float) -> None:
        """Sends the camera if it changed and the last update is 1 / max_rate old."""
        if not self.send or now - self._last_time < 1.0 / self.max_rate:
            return
        state = camera_state(self.view.camera)
        if state == self._last:
            return
        if self.net.send("view", {"view": self.label, **state}, latest=f"view:{self.label}"):
            self.sent += 1
            self._last, self._last_time = state, now  # a state no peer got is not sent: it goes when one is there

    def receive(self, peer: Peer, body: dict) -> None:
        self.received += 1
        state = {k: v for k, v in body.items() if k != "view"}
        name = f"{peer.name}:{body['view']}"
        self.remote_views[name] = state
        if self.show_peers:
            try:
                self.view._v.set_frustum(name, remote_camera(state), list(self.color))
            except ValueError as exc:  # a camera this build cannot reproduce: say so, keep serving
                log(logging.WARNING, f"cannot show the view of {peer.describe()}: {exc}")
                return
            self._frustums[name] = peer.instance
        if self.follow:
            apply_state(self.view.camera, state)
            self.followed += 1
            self._last = camera_state(self.view.camera)  # what we have now came from the peer: not echoed

    def peer_gone(self, peer: Peer) -> None:
        for name, instance in list(self._frustums.items()):
            if instance == peer.instance:
                self.view._v.remove_overlay(name)
                del self._frustums[name]
        for name in [n for n in self.remote_views if n.startswith(f"{peer.name}:")]:
            del self.remote_views[name]

    def close(self) -> None:
        for name in self._frustums:
            self.view._v.remove_overlay(name)
        self._frustums.clear()

    def __repr__(self) -> str:
        how = "/".join(w for w, on in (("send", self.send), ("follow", self.follow), ("show", self.show_peers)) if on)
        return f"<SharedView {self.label!r} {how or 'idle'} sent={self.sent} received={self.received}>"
