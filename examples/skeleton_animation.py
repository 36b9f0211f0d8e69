"""Skeletal animation: load a motion capture, skin a mesh to it, pose it,
play it back, save it, and replay the script log.

    python examples/skeleton_animation.py BVH OUT_DIR

The mesh is a tube around the left leg (hip, knee, ankle), built here and
skinned with computed weights and dual quaternions.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import openflipper as of


def tube(points: np.ndarray, radius: float, rings_per_segment: int = 12, segments: int = 24):
    """Vertices and triangles of a tube along a polyline."""
    rings = []
    for a, b in zip(points[:-1], points[1:]):
        axis = (b - a) / np.linalg.norm(b - a)
        u = np.cross(axis, [1.0, 0, 0] if abs(axis[0]) < 0.9 else [0, 1.0, 0])
        u /= np.linalg.norm(u)
        v = np.cross(axis, u)
        angles = np.linspace(0, 2 * np.pi, segments, endpoint=False)
        for t in np.linspace(0, 1, rings_per_segment, endpoint=False):
            c = a + t * (b - a)
            rings.append(c + radius * (np.cos(angles)[:, None] * u + np.sin(angles)[:, None] * v))
    verts = np.concatenate(rings)
    faces = []
    for r in range(len(rings) - 1):
        for s in range(segments):
            a0, a1 = r * segments + s, r * segments + (s + 1) % segments
            faces += [[a0, a1, a1 + segments], [a0, a1 + segments, a0 + segments]]
    return verts, np.array(faces)


def main(bvh: str, out: Path) -> None:
    scene = of.Scene()
    skel = scene.load(bvh)
    take = skel.animations["take"]
    print(f"loaded {Path(bvh).name}: {skel.n_joints} joints, frames {take.frames.shape}, {take.fps:.0f} fps")

    leg = [skel.joint_index(n) for n in ("LeftUpLeg", "LeftLeg", "LeftFoot")]
    rest = skel.rest_pose()[leg, :3, 3]
    verts, faces = tube(rest, radius=1.0)
    mesh = scene.add(of.TriangleMesh.from_arrays(verts, faces))
    mesh.name = "left leg"
    scene.plugins.skeleton.attach(mesh, skel, method="dual_quaternion")

    scene.animation.set_frame(skel, 100)
    knee = skel.pose(frame=100)[leg[1], :3, 3]
    print(f"frame 100: knee at {np.round(knee, 2).tolist()}, tube moved {np.abs(mesh.points - verts).max():.2f} units")

    playback = scene.animation.play(skel, fps=30)  # a quarter of the capture's 120 fps: every 4th frame
    shown = sum(1 for _ in playback.frames())
    print(f"played {shown} samples at 30 fps, ending at frame {skel.frame:.2f}")

    scene.save(skel, out / "walk.bvh")
    again = of.Scene().load(out / "walk.bvh")
    same = np.array_equal(again.animations["take"].frames, take.frames)
    print(f"saved walk.bvh: reads back bit for bit: {same}")

    replayed = of.Scene()
    replayed.replay(scene.script_log())
    print(f"replayed scene matches: {np.array_equal(replayed.object(mesh.id).points, mesh.points)}")


if __name__ == "__main__":
    main(sys.argv[1], Path(sys.argv[2]))
