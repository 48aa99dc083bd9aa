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
from analysis import sph_kernels
from analysis.sph_pairs import NeighbourPairs
from analysis.wake_results import read_run


def neighbour_pairs(x, h, kernel="cubic_spline") -> NeighbourPairs:
    """The neighbour pairs of x within h with their kernel gradients (analysis/sph_pairs.py)."""
    return NeighbourPairs(x, h, kernel)


def velocity_gradient(x, v, volume, h, kernel="cubic_spline", pairs=None):
    """Corrected SPH velocity gradient G_i[a, b] = d v_a / d x_b, shape (N, 3, 3), with the run's
    kernel (analysis/sph_kernels.py); pairs: neighbour_pairs(x, h, kernel) if already at hand."""
    pairs = neighbour_pairs(x, h, kernel) if pairs is None else pairs
    n, i, j, xij = pairs.n, pairs.i, pairs.j, pairs.xij
    volume = np.asarray(volume, float)
    # Each pair once: grad_j W_ji = -grad_i W_ij and v_i - v_j = -(v_j - v_i), so particle j gets
    # V_i times the term particle i gets V_j times.
    fj, fi = pairs.f * volume[j], pairs.f * volume[i]
    vj, vi = pairs.gather(v, "j"), pairs.gather(v, "i")
    dv = [vj[a] - vi[a] for a in range(3)]
    g = np.empty((n, 3, 3))
    m = np.empty((n, 3, 3))
    term = np.empty(len(i))
    for a in range(3):
        for b in range(3):
            np.multiply(dv[a], xij[b], out=term)  # (v_j - v_i)_a (x_ij)_b, times f V by sum_ends
            g[:, a, b] = pairs.sum_ends(term, fi, fj)
            if b >= a:  # (x_j - x_i) (x) x_ij f is symmetric
                np.multiply(xij[a], xij[b], out=term)
                m[:, a, b] = -pairs.sum_ends(term, fi, fj)
            else:
                m[:, a, b] = m[:, b, a]
    # Correction: G L^-1 with L = sum V (x_j - x_i) (x) gradW, the identity on a full neighbourhood.
    eye = np.broadcast_to(np.eye(3), m.shape)
    ok = np.abs(np.linalg.det(m)) > 1e-6
    m = np.where(ok[:, None, None], m, eye)
    return np.einsum("nab,nbc->nac", g, np.linalg.inv(m))


def vorticity(x, v, volume, h, kernel="cubic_spline", pairs=None):
    """omega = curl v, shape (N, 3), 1/s."""
    g = velocity_gradient(x, v, volume, h, kernel, pairs)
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


def box_metrics(x, volume, omega, box, axis_point, axis_dir, annulus) -> dict:
    """Liquid count, enstrophy, mean |omega| and ring coherence of the particles in `box`."""
    sel = in_box(x, *box)
    w = np.linalg.norm(omega[sel], axis=1)
    return {
        "liquid_in_box": int(sel.sum()),
        "enstrophy": float(0.5 * np.sum(volume[sel] * w**2)),
        "mean_abs_vorticity": float(w.mean()) if w.size else float("nan"),
        "ring_coherence": ring_coherence(x[sel], omega[sel], axis_point, axis_dir, *annulus),
    }


def frame_metrics(frame, h, rest_density, mass, box, axis_point, axis_dir, annulus, kernel="cubic_spline"):
    """Enstrophy, mean |omega| and ring coherence of the liquid in `box`. The vorticity is
    evaluated on the liquid within h of the box only: its particles' neighbourhoods are complete
    there, so the sums are those over all the liquid (in another order)."""
    x, v = np.asarray(frame["positions"], float), np.asarray(frame["velocities"], float)
    volume = mass / np.asarray(frame["density"], float)
    near = in_box(x, np.asarray(box[0]) - h, np.asarray(box[1]) + h)
    x, v, volume = x[near], v[near], volume[near]
    omega = vorticity(x, v, volume, h, kernel)
    return dict(time=float(frame["time"]), **box_metrics(x, volume, omega, box, axis_point, axis_dir, annulus))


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
