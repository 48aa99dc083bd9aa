"""Wake metrics computed the same way for every variant, from the liquid particles of a frame.

- vorticity: SPH velocity gradient with the first-order correction (Bonet & Lok 1999), so that it
  is exact for linear velocity fields, omega = curl v;
- enstrophy (1/2 sum V |omega|^2, m^3/s^2) and mean |omega| (1/s) of the liquid inside a box (the
  wake formation region Cv);
- ring coherence: |sum omega . e_theta| / sum |omega| over an annulus around the wake axis: 1 for a
  perfect ring, near 0 for randomly oriented vorticity.

    /usr/bin/python3 -m analysis.wake_metrics RUN.h5 --box XMIN YMIN ZMIN XMAX YMAX ZMAX \\
        --axis-point X Y Z --axis-dir 1 0 0 --annulus RMIN RMAX --csv metrics.csv
"""
from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from analysis import sph_kernels
from analysis.wake_results import read_run


def velocity_gradient(x, v, volume, h, kernel="cubic_spline"):
    """Corrected SPH velocity gradient G_i[a, b] = d v_a / d x_b, shape (N, 3, 3), with the run's
    kernel (analysis/sph_kernels.py)."""
    pairs = cKDTree(x).query_pairs(h, output_type="ndarray")
    i, j = np.concatenate([pairs[:, 0], pairs[:, 1]]), np.concatenate([pairs[:, 1], pairs[:, 0]])
    xij = x[i] - x[j]
    grad = xij * sph_kernels.grad_factor(np.linalg.norm(xij, axis=1), h, kernel)[:, None]  # grad_i W_ij
    vol = volume[j][:, None, None]
    g = np.zeros((len(x), 3, 3))
    m = np.zeros((len(x), 3, 3))
    np.add.at(g, i, vol * (v[j] - v[i])[:, :, None] * grad[:, None, :])
    np.add.at(m, i, vol * (x[j] - x[i])[:, :, None] * grad[:, None, :])
    # Correction: G L^-1 with L = sum V (x_j - x_i) (x) gradW, the identity on a full neighbourhood.
    eye = np.broadcast_to(np.eye(3), m.shape)
    ok = np.abs(np.linalg.det(m)) > 1e-6
    m = np.where(ok[:, None, None], m, eye)
    return np.einsum("nab,nbc->nac", g, np.linalg.inv(m))


def vorticity(x, v, volume, h, kernel="cubic_spline"):
    """omega = curl v, shape (N, 3), 1/s."""
    g = velocity_gradient(x, v, volume, h, kernel)
    return np.stack([g[:, 2, 1] - g[:, 1, 2], g[:, 0, 2] - g[:, 2, 0], g[:, 1, 0] - g[:, 0, 1]], axis=1)


def in_box(x, lo, hi):
    return np.all((x >= np.asarray(lo)) & (x <= np.asarray(hi)), axis=1)


def ring_coherence(x, omega, axis_point, axis_dir, r_min, r_max):
    """|sum omega . e_theta| / sum |omega| over r_min <= distance from the axis <= r_max."""
    d = np.asarray(axis_dir, float)
    d = d / np.linalg.norm(d)
    rel = x - np.asarray(axis_point, float)
    radial = rel - np.outer(rel @ d, d)
    r = np.linalg.norm(radial, axis=1)
    sel = (r >= r_min) & (r <= r_max) & (r > 0)
    if not np.any(sel):
        return float("nan")
    e_theta = np.cross(d, radial[sel] / r[sel, None])
    total = np.linalg.norm(omega[sel], axis=1).sum()
    return float(abs(np.einsum("ij,ij->i", omega[sel], e_theta).sum()) / total) if total > 0 else float("nan")


def frame_metrics(frame, h, rest_density, mass, box, axis_point, axis_dir, annulus, kernel="cubic_spline"):
    x, v = frame["positions"], frame["velocities"]
    volume = mass / frame["density"]
    omega = vorticity(x, v, volume, h, kernel)
    sel = in_box(x, *box)
    w = np.linalg.norm(omega[sel], axis=1)
    return {
        "time": float(frame["time"]),
        "liquid_in_box": int(sel.sum()),
        "enstrophy": float(0.5 * np.sum(volume[sel] * w**2)),
        "mean_abs_vorticity": float(w.mean()) if w.size else float("nan"),
        "ring_coherence": ring_coherence(x[sel], omega[sel], axis_point, axis_dir, *annulus),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--box", type=float, nargs=6, required=True, metavar="C")
    ap.add_argument("--axis-point", type=float, nargs=3, required=True)
    ap.add_argument("--axis-dir", type=float, nargs=3, default=[1.0, 0.0, 0.0])
    ap.add_argument("--annulus", type=float, nargs=2, required=True, metavar="R")
    ap.add_argument("--csv", type=Path, default=Path("wake_metrics.csv"))
    a = ap.parse_args(argv)
    run = read_run(a.run)
    h = run.parameters["discretisation"]["support_radius"]
    s = run.parameters["discretisation"]["spacing"]
    rho0 = run.parameters["fluid"]["rest_density"]
    kernel = sph_kernels.kernel_of(run.parameters)
    rows = [frame_metrics(run.frame(k), h, rho0, rho0 * s**3, (a.box[:3], a.box[3:]), a.axis_point,
                          a.axis_dir, a.annulus, kernel) for k in range(len(run.frame_names))]
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wake_metrics: {len(rows)} frames -> {a.csv}")


if __name__ == "__main__":
    main()
