"""Skeletal animation on a Scene: ``scene.animation``.

``set_frame`` and ``set_time`` are the skeleton plug-in's registered
functions: each is one logged, undoable change, and the meshes bound to the
skeleton follow it. Playback shows frames without logging each (every frame
is announced as a Geometry update, as any pose change is, but the recorder
records none of them, nor the bound meshes' points they move): where it
pauses or stops, the pose it reached is logged once, as one ``set_frame``
whose undo goes back to the pose before playback::

    pb = scene.animation.play(skel, "take", fps=30)    # a Playback, started
    for t in pb.frames(): view.snapshot()               # batch: every sample, as fast as consumed
    pb.run()                                            # or in real time, blocking
    scene.animation.tick()                              # or sampled at the wall clock (an app's timer)
    pb.scrub(2.0); pb.commit()                          # a timeline's slider: shown while dragged, logged once released

``fps`` is the display rate: samples are ``speed / fps`` seconds of
animation apart, and a sample between two frames is interpolated
(translations linearly, rotations by slerp). An animation spans its first
to its last frame, ``(n_frames - 1) * frame_time`` seconds.
"""
from __future__ import annotations

import math
import time as _time
from typing import Iterator

from . import _core


class Playback:
    """One animation of one skeleton playing at a display rate (see the module)."""

    def __init__(self, control: "AnimationControl", skel: _core.Skeleton, animation: str, fps: float | None,
                 speed: float, loop: bool, start: float, paused: bool = False):
        anim = skel.animations[animation]
        if fps is not None and not fps > 0:
            raise ValueError(f"fps must be > 0, got {fps}")
        if not math.isfinite(speed) or speed == 0:
            raise ValueError(f"speed must be a finite non-zero number, got {speed}")
        self.skeleton, self.animation = skel, animation
        self.fps = float(fps) if fps is not None else anim.fps
        self.speed, self.loop = float(speed), bool(loop)
        self._control = control
        self._frame_time = anim.frame_time
        self._span = max(anim.n_frames - 1, 0) * anim.frame_time
        self._committed = (skel.animation, skel.frame)  # the pose undo goes back to
        self._time = self._clamp(float(start))
        self._clock: float | None = None  # wall-clock time at which self._time was shown
        self._playing = not paused
        self._show(self._time)

    # -- state ----------------------------------------------------------------
    @property
    def time(self) -> float:
        """Animation time shown, in seconds."""
        return self._time

    @property
    def frame(self) -> float:
        """Frame shown (fractional between two frames)."""
        return self._frame_of(self._time)

    @property
    def playing(self) -> bool:
        return self._playing

    @property
    def finished(self) -> bool:
        """True once a non-looping playback passed the end (it then stops itself)."""
        return not self.loop and not self._within(self._time + self._step())

    # -- driving ----------------------------------------------------------------
    def frames(self) -> Iterator[float]:
        """Shows each sample in turn and yields its time; stops (and logs) after the last."""
        while self._playing:
            yield self._time
            nxt = self._time + self._step()
            if not self.loop and not self._within(nxt):
                break
            self._time = self._wrap(nxt)
            self._show(self._time)
        self.stop()

    def tick(self, now: float | None = None) -> float:
        """Shows the sample due at wall-clock time ``now`` (default: time.monotonic()); returns the frame."""
        if not self._playing:
            return self.frame
        now = _time.monotonic() if now is None else now
        if self._clock is None:
            self._clock = now
        samples = math.floor((now - self._clock) * self.fps + 1e-9)
        target = self._time + samples * self._step()
        if samples:
            self._clock += samples / self.fps
        if not self.loop and not self._within(target):
            self._time = self._clamp(target)
            self._show(self._time)
            self.stop()
        elif samples:
            self._time = self._wrap(target)
            self._show(self._time)
        return self.frame

    def run(self) -> None:
        """Plays in real time until the end (a looping playback: until paused or stopped elsewhere)."""
        while self._playing:
            self.tick()
            if self._playing:
                _time.sleep(max(0.0, self._clock + 1.0 / self.fps - _time.monotonic()) if self._clock else 1.0 / self.fps)

    def seek(self, seconds: float) -> None:
        """Shows the animation at ``seconds`` (clamped into it); playing goes on from there, paused it is logged."""
        self.scrub(seconds)
        if not self._playing:
            self.commit()

    def scrub(self, seconds: float) -> None:
        """Shows the animation at ``seconds`` (clamped into it) without logging it: a slider being dragged.
        Playing goes on from there; paused, :meth:`commit` logs the pose reached (the slider released)."""
        self._time = self._clamp(float(seconds))
        self._clock = None
        self._show(self._time)

    def commit(self) -> None:
        """Logs the pose this playback shows as one set_frame (undoable back to the pose logged before), unless it
        is that one or the skeleton shows another since (an undo)."""
        if self.skeleton.deleted:
            return
        current = (self.skeleton.animation, self.skeleton.frame)
        if current != self._shown or current == self._committed:
            return
        frame = self.skeleton.frame
        before_anim, before_frame = self._committed
        # The pose before is shown again silently, so the logged change's undo goes back to it.
        self.skeleton._show_pose(before_anim or "", before_frame)
        self._control.scene.plugins.skeleton.set_frame(self.skeleton, frame, animation=self.animation)
        self._committed = (self.animation, frame)

    def pause(self) -> None:
        """Stops advancing and logs the pose reached (one set_frame); resume() goes on."""
        if self._playing:
            self._playing = False
            self.commit()

    def resume(self) -> None:
        if not self._playing and self._control._playbacks.get(self.skeleton.id) is self:
            current = (self.skeleton.animation, self.skeleton.frame)
            if current != self._shown:  # changed since (an undo): that is the pose recorded
                self._committed = current
            self._playing, self._clock = True, None

    def stop(self) -> None:
        """Ends the playback, logging the pose reached (one set_frame, undoable back to the pose before)."""
        self._playing = False
        if self._control._playbacks.get(self.skeleton.id) is self:
            del self._control._playbacks[self.skeleton.id]
            self.commit()

    # -- helpers --------------------------------------------------------------
    def _step(self) -> float:
        return self.speed / self.fps

    def _within(self, t: float) -> bool:
        return -1e-9 <= t <= self._span + 1e-9

    def _clamp(self, t: float) -> float:
        return min(max(t, 0.0), self._span)

    def _wrap(self, t: float) -> float:
        if self._within(t) or self._span == 0:
            return self._clamp(t)
        return t % self._span

    def _frame_of(self, t: float) -> float:
        f = t / self._frame_time
        r = round(f)
        return float(r) if abs(f - r) < 1e-9 else f

    def _show(self, t: float) -> None:
        self._shown = (self.animation, self._frame_of(t))
        self.skeleton._show_pose(*self._shown)

    def __repr__(self) -> str:
        state = "playing" if self._playing else "paused"
        return f"<Playback '{self.animation}' of {self.skeleton!r} at frame {self.frame:g}, {self.fps:g} fps, {state}>"


class AnimationControl:
    """``scene.animation``: poses and playback of the scene's skeletons."""

    def __init__(self, scene):
        self.scene = scene
        self._playbacks: dict[int, Playback] = {}

    def set_frame(self, skel: _core.Skeleton, frame: float, animation: str | None = None) -> _core.Skeleton:
        """Shows ``frame`` (fractional: interpolated) of an animation (default: the one shown, else the first). Logged, undoable."""
        self._stop(skel)
        return self.scene.plugins.skeleton.set_frame(skel, frame, animation=animation or "")

    def set_time(self, skel: _core.Skeleton, seconds: float, animation: str | None = None) -> _core.Skeleton:
        """Shows an animation at ``seconds`` (interpolated between frames). Logged, undoable."""
        self._stop(skel)
        return self.scene.plugins.skeleton.set_time(skel, seconds, animation=animation or "")

    def set_rest(self, skel: _core.Skeleton) -> _core.Skeleton:
        """Shows the rest pose. Logged, undoable."""
        self._stop(skel)
        return self.scene.plugins.skeleton.set_rest(skel)

    def play(self, skel: _core.Skeleton, animation: str | None = None, *, fps: float | None = None, speed: float = 1.0,
             loop: bool = False, start: float = 0.0, paused: bool = False) -> Playback:
        """Starts playing an animation (default: the one shown, else the first) and returns its Playback.

        fps: display rate (default: the animation's own); speed: animation seconds per wall-clock second;
        start: animation time to begin at; paused: shown at start, waiting for resume() (a timeline's state).
        A skeleton plays one animation at a time: this stops the one before."""
        self.scene._check_mine(skel)
        if animation is None:
            animation = skel.animation or next(iter(skel.animations), None)
            if animation is None:
                raise ValueError(f"{skel!r} has no animation to play")
        skel.animations[animation]  # KeyError naming the animations before the playback going on stops
        self._stop(skel)
        pb = Playback(self, skel, animation, fps, speed, loop, start, paused)
        self._playbacks[skel.id] = pb
        return pb

    def toggle(self, skel: _core.Skeleton, animation: str | None = None) -> Playback:
        """Play / pause, as a timeline's button: pauses the skeleton's playback if it plays (recording the pose),
        resumes it if it is paused on this animation, else plays the animation (default: the one shown, else the
        first) from the frame shown (from the start when that is another animation's or the last frame)."""
        pb = self._playbacks.get(skel.id)
        if pb and pb.playing and animation in (None, pb.animation):
            pb.pause()
            return pb
        if pb and animation in (None, pb.animation) and not pb.finished:
            pb.resume()
            return pb
        animation = animation or skel.animation or next(iter(skel.animations), None)
        if animation is None:
            raise ValueError(f"{skel!r} has no animation to play")
        last = skel.animations[animation].n_frames - 1
        start = skel.frame * skel.animations[animation].frame_time if skel.animation == animation and skel.frame < last else 0.0
        return self.play(skel, animation, start=start)

    def scrub(self, skel: _core.Skeleton, frame: float, animation: str | None = None, *, release: bool = False) -> Playback:
        """Shows ``frame`` as a timeline's slider does: not recorded while it is dragged; ``release=True`` (the
        slider let go) records the pose once unless a playback goes on playing from there. Uses the skeleton's
        playback of that animation (default: the one shown, else the first), or a new paused one."""
        pb = self._playbacks.get(skel.id)
        if pb is None or animation not in (None, pb.animation):
            pb = self.play(skel, animation, start=0.0, paused=True)
        pb.scrub(float(frame) * skel.animations[pb.animation].frame_time)
        if release and not pb.playing:
            pb.commit()
        return pb

    def any_playing(self) -> bool:
        """Whether some skeleton of the scene plays (an app's timer runs while one does)."""
        return any(pb.playing and not pb.skeleton.deleted for pb in self._playbacks.values())

    def playback(self, skel: _core.Skeleton) -> Playback | None:
        """The skeleton's playback, or None."""
        return self._playbacks.get(skel.id)

    def pause(self, skel: _core.Skeleton) -> None:
        if pb := self._playbacks.get(skel.id):
            pb.pause()

    def resume(self, skel: _core.Skeleton) -> None:
        if pb := self._playbacks.get(skel.id):
            pb.resume()

    def stop(self, skel: _core.Skeleton) -> None:
        self._stop(skel)

    def playing(self, skel: _core.Skeleton) -> bool:
        pb = self._playbacks.get(skel.id)
        return bool(pb and pb.playing)

    def tick(self, now: float | None = None) -> None:
        """Advances every playing playback to wall-clock time ``now`` (an app's timer calls this)."""
        for pb in list(self._playbacks.values()):
            if pb.skeleton.deleted:
                self._playbacks.pop(pb.skeleton.id, None)
            elif pb.playing:
                pb.tick(now)

    def _stop(self, skel: _core.Skeleton) -> None:
        if pb := self._playbacks.get(skel.id):
            pb.stop()


class AnimationMixin:
    """Scene.animation (see openflipper.animation)."""

    @property
    def animation(self) -> AnimationControl:
        """Poses and playback of this scene's skeletons."""
        control = self.__dict__.get("_animation_control")
        if control is None:
            control = self.__dict__["_animation_control"] = AnimationControl(self)
        return control
