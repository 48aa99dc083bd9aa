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
from analysis.wake_metrics import in_box, neighbour_pairs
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


def surface_curvature(x, volume, h, threshold=None, max_curvature=None, kernel="cubic_spline", pairs=None):
    """Surface flags (N,) bool, unit normals (N, 3) (0 off the surface) and kappa (N,) 1/m (0 off).

    x (N, 3) m, volume (N,) m^3, h the support radius; threshold l0 and max_curvature as the
    scene's surface_tension section: None or 0 (what a run records for "default") give 0.5/h and
    4/h, as SurfaceTensionParameters::thresholdFor / maxCurvatureFor; kernel the run's
    (analysis/sph_kernels.py); pairs the neighbour pairs (wake_metrics.neighbour_pairs, with this
    h and kernel) if already at hand.
    """
    x = np.asarray(x, float)
    n = len(x)
    volume = np.broadcast_to(np.asarray(volume, float), (n,))
    l0 = threshold if threshold else 0.5 / h
    kmax = max_curvature if max_curvature else 4.0 / h
    pairs = neighbour_pairs(x, h, kernel) if pairs is None else pairs
    i, j = pairs.i, pairs.j
    fj, fi = pairs.f * volume[j], pairs.f * volume[i]
    # Each pair once: grad c_i gains V_j grad_i W_ij, grad c_j gains V_i grad_j W_ji = -V_i grad_i W_ij.
    grad = np.stack([pairs.sum_ends(c, fi, fj, sign_j=-1.0) for c in pairs.xij], axis=1)
    g = np.linalg.norm(grad, axis=1)
    on = g > l0
    normal = np.where(on[:, None], grad / np.where(on, g, 1.0)[:, None], 0.0)
    keep = np.nonzero(on[i] & on[j])[0]  # only surface particles need kappa; only B neighbours enter
    i, j, fi, fj, r2 = i[keep], j[keep], fi[keep], fj[keep], pairs.r2[keep]
    xij = [c[keep] for c in pairs.xij]
    nt = np.ascontiguousarray(normal.T)
    # With gradW = x_ij f: (n_i - n_j).gradW is the same seen from i and from j (x_ji = -x_ij,
    # n_j - n_i = -(n_i - n_j)); the tangential term (x_ij - (x_ij.n) n).gradW =
    # f (|x_ij|^2 - (x_ij.n)^2) takes each end's own normal.
    ni = xij[0] * nt[0][i] + xij[1] * nt[1][i] + xij[2] * nt[2][i]
    nj = xij[0] * nt[0][j] + xij[1] * nt[1][j] + xij[2] * nt[2][j]
    num = ni - nj
    num = np.bincount(i, weights=num * fj, minlength=n) + np.bincount(j, weights=num * fi, minlength=n)
    den = (np.bincount(i, weights=(r2 - ni**2) * fj, minlength=n)
           + np.bincount(j, weights=(r2 - nj**2) * fi, minlength=n))
    div = np.divide(2.0 * num, den, out=np.zeros(n), where=den != 0.0)
    kappa = np.where(on, np.clip(-div, -kmax, kmax), 0.0)
    return on, normal, kappa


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


def curvature_stats(on, kappa, sel, time=math.nan) -> dict:
    """Surface particles among `sel` and their |kappa| statistics."""
    k = np.abs(kappa[on & sel])
    return {
        "time": float(time),
        "surface_count": int(k.size),
        "mean_abs_curvature": float(k.mean()) if k.size else math.nan,
        "p95_abs_curvature": float(np.percentile(k, 95)) if k.size else math.nan,
    }


def surface_stats(frame: dict, params: dict, region=None) -> dict:
    """Surface particles inside `region` = (min, max) (None: all) and their |kappa| statistics.

    With a region only the liquid within 2 h of it is evaluated: kappa of a particle in it needs
    the normals of its neighbours within h, and those need the colour gradient of theirs, so the
    values there are those over all the liquid (summed in another order)."""
    h = params["discretisation"]["support_radius"]
    st = params.get("surface_tension", {})
    x = np.asarray(frame["positions"], float)
    volume = frame_volumes(frame, params)
    if region is not None:
        near = in_box(x, np.asarray(region[0]) - 2 * h, np.asarray(region[1]) + 2 * h)
        x, volume = x[near], volume[near]
    on, _, kappa = surface_curvature(x, volume, h, st.get("threshold"),
                                     st.get("max_curvature"), sph_kernels.kernel_of(params))
    sel = np.ones(len(x), bool) if region is None else in_box(x, *region)
    return curvature_stats(on, kappa, sel, frame.get("time", math.nan))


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
