"""Free-surface curvature statistics, computed the same way for every variant from a frame's liquid.

The operator is the one of the CSF stage (solvers/surface/csf_surface_tension.cpp, its default
`tangential` curvature), evaluated here on the written positions so that runs without surface
tension are measured alike:

- colour c_i = sum_j V_j W_ij and grad c_i = sum_j V_j gradW(x_i - x_j) (Eqs. 11-12), V_j = m_j/rho_j,
  which points into the liquid;
- surface set B = {|grad c_i| > l0}, l0 = 0.5/h by default; n_i = grad c_i / |grad c_i|;
- kappa_i = -(d-1) sum_{j in B} (n_i - n_j).gradW_ij V_j / sum_{j in B} (x_ij - (x_ij.n_i) n_i).gradW_ij V_j
  with d = 3 (normalised_divergence.h), clamped to |kappa| <= 4/h; 2/R on a sphere of radius R.

    /usr/bin/python3 -m analysis.surface_metrics RUN.h5 [--region XMIN YMIN ZMIN XMAX YMAX ZMAX] \\
        --csv surface.csv

Without --region the frame's wake formation region (attributes wake_region_min/max) is used when
the file has it, else every particle.
"""
from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from analysis import sph_kernels
from analysis.wake_metrics import in_box
from analysis.wake_results import read_run


def _pairs(x: np.ndarray, h: float):
    """Ordered neighbour pairs (i, j), i != j, |x_i - x_j| <= h, and x_ij = x_i - x_j."""
    p = cKDTree(x).query_pairs(h, output_type="ndarray")
    i = np.concatenate([p[:, 0], p[:, 1]]).astype(np.intp)
    j = np.concatenate([p[:, 1], p[:, 0]]).astype(np.intp)
    return i, j, x[i] - x[j]


def colour_field(x: np.ndarray, volume: np.ndarray, h: float, kernel: str = "cubic_spline"):
    """c (N,) and grad c (N, 3) in 1/m; the self term adds V_i W(0) to c and nothing to grad c."""
    i, j, xij = _pairs(x, h)
    r = np.linalg.norm(xij, axis=1)
    c = volume * sph_kernels.value(np.zeros(1), h, kernel)[0]
    c = c + np.bincount(i, weights=volume[j] * sph_kernels.value(r, h, kernel), minlength=len(x))
    gw = xij * sph_kernels.grad_factor(r, h, kernel)[:, None] * volume[j][:, None]
    grad = np.stack([np.bincount(i, weights=gw[:, a], minlength=len(x)) for a in range(3)], axis=1)
    return c, grad


def surface_curvature(x, volume, h, threshold=None, max_curvature=None, kernel="cubic_spline"):
    """Surface flags (N,) bool, unit normals (N, 3) (0 off the surface) and kappa (N,) 1/m (0 off).

    x (N, 3) m, volume (N,) m^3, h the support radius; threshold l0 and max_curvature as the
    scene's surface_tension section: None or 0 (what a run records for "default") give 0.5/h and
    4/h, as SurfaceTensionParameters::thresholdFor / maxCurvatureFor; kernel the run's
    (analysis/sph_kernels.py).
    """
    x = np.asarray(x, float)
    volume = np.broadcast_to(np.asarray(volume, float), (len(x),))
    l0 = threshold if threshold else 0.5 / h
    kmax = max_curvature if max_curvature else 4.0 / h
    _, grad = colour_field(x, volume, h, kernel)
    g = np.linalg.norm(grad, axis=1)
    on = g > l0
    n = np.where(on[:, None], grad / np.where(on, g, 1.0)[:, None], 0.0)
    i, j, xij = _pairs(x, h)
    keep = on[i] & on[j]  # only surface particles need kappa; only B neighbours enter the sums
    i, j, xij = i[keep], j[keep], xij[keep]
    gw = xij * (sph_kernels.grad_factor(np.linalg.norm(xij, axis=1), h, kernel) * volume[j])[:, None]
    num = np.einsum("ij,ij->i", n[i] - n[j], gw)
    tangential = xij - n[i] * np.einsum("ij,ij->i", xij, n[i])[:, None]
    den = np.einsum("ij,ij->i", tangential, gw)
    num = np.bincount(i, weights=num, minlength=len(x))
    den = np.bincount(i, weights=den, minlength=len(x))
    div = np.divide(2.0 * num, den, out=np.zeros(len(x)), where=den != 0.0)
    kappa = np.where(on, np.clip(-div, -kmax, kmax), 0.0)
    return on, n, kappa


def frame_volumes(frame: dict, params: dict) -> np.ndarray:
    """V_j = m_j / rho_j with m = rho0 s^3; V = s^3 when the frame has no density."""
    s = params["discretisation"]["spacing"]
    n = len(frame["positions"])
    if "density" not in frame:
        return np.full(n, s**3)
    rho0 = params.get("fluid", {}).get("rest_density", 1000.0)
    return rho0 * s**3 / np.asarray(frame["density"], float)


def frame_region(frame: dict):
    """The frame's wake formation region (min, max), or None when the file has none."""
    if "wake_region_min" in frame and "wake_region_max" in frame:
        return np.asarray(frame["wake_region_min"], float), np.asarray(frame["wake_region_max"], float)
    return None


def surface_stats(frame: dict, params: dict, region=None) -> dict:
    """Surface particles inside `region` = (min, max) (None: all) and their |kappa| statistics."""
    h = params["discretisation"]["support_radius"]
    st = params.get("surface_tension", {})
    x = np.asarray(frame["positions"], float)
    on, _, kappa = surface_curvature(x, frame_volumes(frame, params), h, st.get("threshold"),
                                     st.get("max_curvature"), sph_kernels.kernel_of(params))
    sel = on if region is None else on & in_box(x, *region)
    k = np.abs(kappa[sel])
    return {
        "time": float(frame.get("time", math.nan)),
        "surface_count": int(sel.sum()),
        "mean_abs_curvature": float(k.mean()) if k.size else math.nan,
        "p95_abs_curvature": float(np.percentile(k, 95)) if k.size else math.nan,
    }


def run_surface_stats(run, region=None) -> list[dict]:
    """surface_stats of every frame; region None uses each frame's wake region if it has one."""
    rows = []
    for k in range(len(run.frame_names)):
        fr = run.frame(k)
        rows.append(surface_stats(fr, run.parameters, region if region is not None else frame_region(fr)))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--region", type=float, nargs=6, default=None, metavar="C")
    ap.add_argument("--csv", type=Path, default=Path("surface_metrics.csv"))
    a = ap.parse_args(argv)
    run = read_run(a.run)
    if not run.frame_names:
        raise SystemExit(f"surface_metrics: {a.run} has no frames")
    region = None if a.region is None else (np.array(a.region[:3]), np.array(a.region[3:]))
    rows = run_surface_stats(run, region)
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"surface_metrics: {len(rows)} frames -> {a.csv}")


if __name__ == "__main__":
    main()
