"""Side view of one frame: liquid particles coloured by speed, boundary particles in grey.

    /usr/bin/python3 analysis/plot_frame.py RUN.h5 --frame -1 --png frame.png
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from figures import save_figure  # noqa: E402
from wake_results import read_run  # noqa: E402


def plot(path, frame: int, png: Path):
    run = read_run(path)
    fr = run.frame(frame)
    with h5py.File(path, "r") as f:
        boundary = f["boundary/positions"][()]
    x, v = fr["positions"], fr["velocities"]
    speed = np.linalg.norm(v, axis=1)
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.scatter(boundary[:, 0], boundary[:, 2], s=1, c="0.75", label="boundary")
    sc = ax.scatter(x[:, 0], x[:, 2], s=2, c=speed, cmap="viridis", label="liquid")
    fig.colorbar(sc, ax=ax, label="|v| (m/s)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title(f"{run.scene} / {run.variant}: t = {float(fr['time']):.3f} s, {len(x)} liquid particles")
    save_figure(fig, png)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--frame", type=int, default=-1)
    ap.add_argument("--png", default="frame.png")
    a = ap.parse_args(argv)
    plot(a.run, a.frame, Path(a.png))


if __name__ == "__main__":
    main()
