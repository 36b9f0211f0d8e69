"""Stable object ids: the name every instance uses for one object.

Local integer ids differ between instances (each numbers its own objects),
so messages name objects by a stable id: ``"<scene prefix>:<local id>"``
where the object was made, recorded by every instance that makes its copy
from a message (``bind``). The prefix is random per scene, so two scenes
never hand out the same stable id.
"""
from __future__ import annotations

import re
import uuid

STABLE_ID = re.compile(r"^[0-9a-f]{12}:[0-9]{1,18}$")


class StableIds:
    def __init__(self, scene):
        self._scene = scene
        self.prefix = uuid.uuid4().hex[:12]
        self._by_local: dict[int, str] = {}
        self._by_stable: dict[str, int] = {}

    def of(self, obj) -> str:
        """The stable id of obj (made here on first use when obj came from no message)."""
        return self.of_id(self._scene._check_mine(obj).id)

    def of_id(self, oid: int) -> str:
        """The stable id of this scene's object oid (also once it is removed: a removal names it)."""
        sid = self._by_local.get(oid)
        if sid is None:
            sid = f"{self.prefix}:{oid}"
            self._remember(oid, sid)
        return sid

    def bind(self, stable_id: str, obj) -> None:
        """Records that obj is this instance's copy of the object named stable_id."""
        if not isinstance(stable_id, str) or not STABLE_ID.match(stable_id):
            raise ValueError(f"not a stable object id: {stable_id!r}")
        oid = self._scene._check_mine(obj).id
        if self._by_local.get(oid, stable_id) != stable_id:
            raise ValueError(f"object {oid} is already {self._by_local[oid]}, cannot also be {stable_id}")
        other = self._by_stable.get(stable_id)
        if other is not None and other != oid and self._scene.contains(other):
            raise ValueError(f"{stable_id} already names object {other}")
        self._remember(oid, stable_id)

    def object(self, stable_id: str):
        """The local object named stable_id; KeyError when this instance has none (or it was removed)."""
        oid = self._by_stable.get(stable_id)
        if oid is None or not self._scene.contains(oid):
            raise KeyError(f"no object here is {stable_id}")
        return self._scene.object(oid)

    def known(self, stable_id: str) -> bool:
        """Whether this instance has (or had: a removed object stays known) a copy of stable_id."""
        return stable_id in self._by_stable

    def _remember(self, oid: int, sid: str) -> None:
        self._by_local[oid] = sid
        self._by_stable[sid] = oid
