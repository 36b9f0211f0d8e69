#!/usr/bin/env python3
"""Skeletal animation: forward kinematics and skinning, ours against
vectorized numpy, in one run.

  fk    world transforms of all 2752 frames x 31 joints of 01_01.bvh:
        Skeleton.animations['take'].transforms (C++, frames in parallel on
        TBB; the cache is dropped before each run) against numpy vectorized
        over the frames (per joint: its channels' rotation matrices for every
        frame, then one batched matmul with the parent).
  lbs   linear blend skinning of a 1M-vertex mesh, 4 joints per vertex, one
        frame: Skeleton.skin (C++, in parallel) against numpy (gather each
        influence's 3x4 matrix, blend, apply). Also dual quaternions, and the
        whole pose change of a mesh bound with attach (skinning, normals of
        its 2M triangles, the update event), which playback runs per frame.

Targets (issue 20): fk >= 10x numpy; lbs >= 20 frames/s at 1M vertices on
the 2-core machine. Times are the fastest of --repeat runs; the load average
is printed before and after (other builds on the machine slow both sides).

    PYTHONPATH=<build>/pydev python bench/bench_skeleton.py [--repeat 5] [--vertices 1000000]
"""
from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BVH = ROOT.parent / "shared" / "data" / "animation" / "01_01.bvh"
os.environ.setdefault("OPENFLIPPER_PROGRESS", "0")

import openflipper as of  # noqa: E402


def best_of(repeat: int, fn, before=None):
    """(fastest seconds, result of the last run); before() runs untimed ahead of each run."""
    best, out = float("inf"), None
    for _ in range(repeat):
        if before:
            before()
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def axis_matrices(axis: str, degrees: np.ndarray) -> np.ndarray:
    """(F, 3, 3) rotations about one axis."""
    a = np.radians(degrees)
    c, s = np.cos(a), np.sin(a)
    m = np.zeros((len(a), 3, 3))
    i, j = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}[axis]
    k = 3 - i - j
    m[:, k, k] = 1
    m[:, i, i], m[:, i, j], m[:, j, i], m[:, j, j] = c, -s, s, c
    return m


def numpy_fk(parents, offsets, channels, channel_offsets, frames) -> np.ndarray:
    """(F, J, 4, 4) world transforms, vectorized over the frames."""
    F, J = len(frames), len(parents)
    world = np.empty((F, J, 4, 4))
    for j in range(J):
        local = np.zeros((F, 4, 4))
        local[:, 3, 3] = 1
        r = None
        t = np.broadcast_to(offsets[j], (F, 3)).copy()
        for c, name in enumerate(channels[j]):
            col = frames[:, channel_offsets[j] + c]
            if name.endswith("position"):
                t[:, "XYZ".index(name[0])] += col
            else:
                m = axis_matrices(name[0], col)
                r = m if r is None else r @ m
        local[:, :3, :3] = np.eye(3) if r is None else r
        local[:, :3, 3] = t
        world[:, j] = local if parents[j] < 0 else world[:, parents[j]] @ local
    return world


def numpy_lbs(points, joints, weights, skin12) -> np.ndarray:
    """Blend each vertex's k 3x4 matrices, then apply the blend."""
    m = np.zeros((len(points), 12))
    for i in range(joints.shape[1]):
        m += weights[:, i, None] * skin12[joints[:, i]]
    m = m.reshape(-1, 3, 4)
    return np.einsum("vij,vj->vi", m[:, :, :3], points) + m[:, :, 3]


def cylinder_grid(n_vertices: int, skel) -> tuple[np.ndarray, np.ndarray]:
    """A tube of about n_vertices along the skeleton's height (rings x segments), with its triangles."""
    segments = 1000
    rings = max(2, n_vertices // segments)
    lo, hi = skel.bounding_box()
    y = np.linspace(lo[1], hi[1], rings)
    a = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    radius = 0.25 * (hi[0] - lo[0])
    pts = np.empty((rings, segments, 3))
    pts[..., 0] = radius * np.cos(a)[None, :] + 0.5 * (lo[0] + hi[0])
    pts[..., 1] = y[:, None]
    pts[..., 2] = radius * np.sin(a)[None, :] + 0.5 * (lo[2] + hi[2])
    r, s = np.meshgrid(np.arange(rings - 1), np.arange(segments), indexing="ij")
    a0 = r * segments + s
    a1 = r * segments + (s + 1) % segments
    faces = np.concatenate([np.stack([a0, a1, a1 + segments], -1), np.stack([a0, a1 + segments, a0 + segments], -1)])
    return pts.reshape(-1, 3), faces.reshape(-1, 3)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--vertices", type=int, default=1_000_000)
    args = ap.parse_args()
    load_before = os.getloadavg()
    print(f"machine: {os.cpu_count()} cores, load average {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}")

    scene = of.Scene()
    skel = scene.load(BVH)
    anim = skel.animations["take"]
    frames = np.array(anim.frames)
    parents, offsets = skel.parents, np.array(skel.rest_offsets)
    channels, channel_offsets = skel.joint_channels, skel.channel_offsets

    # -- forward kinematics over all frames
    ours_fk, T = best_of(args.repeat, lambda: anim.transforms, before=lambda: skel.update(of.Update.GEOMETRY))
    np_fk, R = best_of(args.repeat, lambda: numpy_fk(parents, offsets, channels, channel_offsets, frames))
    err = float(np.abs(T - R).max())
    print(f"\nfk: {anim.n_frames} frames x {skel.n_joints} joints of {BVH.name} (max difference {err:.1e})")
    print(f"  ours   {ours_fk * 1e3:8.2f} ms  ({anim.n_frames / ours_fk / 1e3:7.1f} k poses/s)")
    print(f"  numpy  {np_fk * 1e3:8.2f} ms  ({anim.n_frames / np_fk / 1e3:7.1f} k poses/s)")
    print(f"  ratio numpy / ours: {np_fk / ours_fk:.1f}x (target >= 10x)")

    # -- skinning 1M vertices, 4 influences
    rng = np.random.default_rng(1)
    pts, faces = cylinder_grid(args.vertices, skel)
    n = len(pts)
    joints = rng.integers(0, skel.n_joints, size=(n, 4))
    weights = rng.random((n, 4))
    weights /= weights.sum(1, keepdims=True)
    f = 1000
    pose, bind = skel.pose(frame=f), skel.rest_pose()
    skin12 = (pose @ np.linalg.inv(bind))[:, :3, :].reshape(-1, 12)
    ours_lbs, P = best_of(args.repeat, lambda: skel.skin(pts, joints, weights, frame=f))
    ours_dqs, _ = best_of(args.repeat, lambda: skel.skin(pts, joints, weights, frame=f, method="dual_quaternion"))
    np_lbs, Q = best_of(args.repeat, lambda: numpy_lbs(pts, joints, weights, skin12))
    err = float(np.abs(P - Q).max())
    print(f"\nlbs: {n:,} vertices x 4 joints, frame {f} (max difference {err:.1e})")
    print(f"  ours  LBS  {ours_lbs * 1e3:8.2f} ms  ({1 / ours_lbs:6.1f} frames/s, target >= 20)")
    print(f"  ours  DQS  {ours_dqs * 1e3:8.2f} ms  ({1 / ours_dqs:6.1f} frames/s)")
    print(f"  numpy LBS  {np_lbs * 1e3:8.2f} ms  ({1 / np_lbs:6.1f} frames/s)")
    print(f"  ratio numpy / ours (LBS): {np_lbs / ours_lbs:.1f}x")

    # -- the pose change of a bound mesh (what playback pays per frame)
    mesh = scene.add(of.TriangleMesh.from_arrays(pts, faces))
    scene.plugins.skeleton.attach(mesh, skel, weights=weights, joints=joints)
    step = iter(range(10**9))
    bound, _ = best_of(args.repeat, lambda: skel._show_pose("take", float(next(step) % anim.n_frames)))
    print(f"\nbound mesh ({mesh.n_vertices:,} vertices, {mesh.n_faces:,} triangles): one pose change, LBS + normals + update")
    print(f"  ours       {bound * 1e3:8.2f} ms  ({1 / bound:6.1f} frames/s)")
    load_after = os.getloadavg()
    print(f"\nload average after: {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f}")


if __name__ == "__main__":
    main()
