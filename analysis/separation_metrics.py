"""Where separation points (Eq. 4) sit on an obstacle: the angle of each from the front
stagnation point, seen from the obstacle's vertical axis, and its histogram over a run.

For a cylinder in cross-flow, real subcritical flows separate near 80-90 degrees from the front
stagnation point (laminar boundary layer); this turns the harness's Re0 criterion into the same
number. Input: wake-run output of a wake variant (frames carry `separation_points`, rows into
/boundary).
"""
from __future__ import annotations

import argparse
import json
import sys

import h5py
import numpy as np


def angles_from_stagnation(points_xy, centre_xy, flow_xy):
    """Angle (degrees, 0..180) between each point's direction from the axis and the upstream
    direction -flow (the front stagnation point), in the horizontal plane."""
    d = np.asarray(points_xy, float) - np.asarray(centre_xy, float)
    up = -np.asarray(flow_xy, float) / np.linalg.norm(flow_xy)
    cosine = (d @ up) / np.maximum(np.linalg.norm(d, axis=1), 1e-300)
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))


def flow_velocity(scene):
    """v0 of a resolved scene: the channel's speed along +x, else its flow_velocity."""
    if "channel" in scene:
        return np.array([scene["channel"]["speed"], 0.0, 0.0])
    return np.asarray(scene.get("flow_velocity", [1.0, 0.0, 0.0]), float)


def run_separation_angles(path, body=1, first_time=0.0):
    """All separation angles of obstacle `body` over the frames at t >= first_time, and the
    number of frames used. The axis is the horizontal centroid of the body's boundary particles."""
    with h5py.File(path, "r") as f:
        bodies = f["boundary/body"][()]
        positions = f["boundary/positions"][()]
        flow = flow_velocity(json.loads(f["parameters"].attrs["scene_json"]))
        mine = bodies == body
        angles, frames = [], 0
        for name in sorted(f["frames"].keys()):
            g = f["frames"][name]
            if g.attrs["time"] < first_time or "separation_points" not in g:
                continue
            at = g["boundary_positions"][()] if "boundary_positions" in g else positions
            centre = at[mine, :2].mean(axis=0)
            rows = g["separation_points"][()]
            rows = rows[mine[rows]]
            angles.append(angles_from_stagnation(at[rows, :2], centre, flow[:2]))
            frames += 1
    return (np.concatenate(angles) if angles else np.empty(0)), frames


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", help="wake-run HDF5 output of a wake variant")
    p.add_argument("--body", type=int, default=1)
    p.add_argument("--from-time", type=float, default=0.0)
    p.add_argument("--bin", type=float, default=10.0, help="bin width in degrees")
    a = p.parse_args(argv)
    angles, frames = run_separation_angles(a.run, a.body, a.from_time)
    if frames == 0:
        sys.exit(f"{a.run}: no frame with separation_points at t >= {a.from_time}")
    edges = np.arange(0.0, 180.0 + a.bin, a.bin)
    counts, _ = np.histogram(angles, edges)
    print(f"{len(angles)} separation points in {frames} frames; mean {angles.mean():.1f} deg, "
          f"median {np.median(angles):.1f} deg" if len(angles) else f"no separation points in {frames} frames")
    for lo, c in zip(edges[:-1], counts):
        print(f"{lo:5.0f}-{lo + a.bin:3.0f} deg {c / max(frames, 1):8.2f} per frame")


if __name__ == "__main__":
    main()
