"""The wake summary's per-frame analysis as it was before it was made fast, kept as an independent
oracle for the tests: every frame read on its own (all of its datasets), the corrected velocity
gradient summed pair by pair with np.add.at over every liquid particle, the surface curvature over
every particle with its neighbour pairs found twice, and the near-wake probes as one kd-tree ball
query per probe and frame. Only the pure helpers that did not change (kernels, ring coherence, the
body and Reynolds numbers) are shared with the code under test."""
from __future__ import annotations

import math

import h5py
import numpy as np
from scipy.spatial import cKDTree

from analysis import sph_kernels
from analysis.near_wake import PROBE_X_OVER_D, PROBE_Y_OVER_D, SURFACE_BOX_HALF_WIDTH_OVER_D
from analysis.near_wake import SURFACE_BOX_X_OVER_D, body_of
from analysis.wake_metrics import in_box, ring_coherence
from analysis.wake_results import flow_direction, read_run


def velocity_gradient(x, v, volume, h, kernel="cubic_spline"):
    pairs = cKDTree(x).query_pairs(h, output_type="ndarray")
    i, j = np.concatenate([pairs[:, 0], pairs[:, 1]]), np.concatenate([pairs[:, 1], pairs[:, 0]])
    xij = x[i] - x[j]
    grad = xij * sph_kernels.grad_factor(np.linalg.norm(xij, axis=1), h, kernel)[:, None]
    vol = volume[j][:, None, None]
    g = np.zeros((len(x), 3, 3))
    m = np.zeros((len(x), 3, 3))
    np.add.at(g, i, vol * (v[j] - v[i])[:, :, None] * grad[:, None, :])
    np.add.at(m, i, vol * (x[j] - x[i])[:, :, None] * grad[:, None, :])
    eye = np.broadcast_to(np.eye(3), m.shape)
    ok = np.abs(np.linalg.det(m)) > 1e-6
    m = np.where(ok[:, None, None], m, eye)
    return np.einsum("nab,nbc->nac", g, np.linalg.inv(m))


def vorticity(x, v, volume, h, kernel="cubic_spline"):
    g = velocity_gradient(x, v, volume, h, kernel)
    return np.stack([g[:, 2, 1] - g[:, 1, 2], g[:, 0, 2] - g[:, 2, 0], g[:, 1, 0] - g[:, 0, 1]], axis=1)


def frame_metrics(frame, h, mass, box, axis_point, axis_dir, annulus, kernel):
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


def _pairs(x, h):
    p = cKDTree(x).query_pairs(h, output_type="ndarray")
    i = np.concatenate([p[:, 0], p[:, 1]]).astype(np.intp)
    j = np.concatenate([p[:, 1], p[:, 0]]).astype(np.intp)
    return i, j, x[i] - x[j]


def surface_curvature(x, volume, h, threshold, max_curvature, kernel):
    l0 = threshold if threshold else 0.5 / h
    kmax = max_curvature if max_curvature else 4.0 / h
    i, j, xij = _pairs(x, h)
    r = np.linalg.norm(xij, axis=1)
    gw = xij * sph_kernels.grad_factor(r, h, kernel)[:, None] * volume[j][:, None]
    grad = np.stack([np.bincount(i, weights=gw[:, a], minlength=len(x)) for a in range(3)], axis=1)
    g = np.linalg.norm(grad, axis=1)
    on = g > l0
    n = np.where(on[:, None], grad / np.where(on, g, 1.0)[:, None], 0.0)
    i, j, xij = _pairs(x, h)
    keep = on[i] & on[j]
    i, j, xij = i[keep], j[keep], xij[keep]
    gw = xij * (sph_kernels.grad_factor(np.linalg.norm(xij, axis=1), h, kernel) * volume[j])[:, None]
    num = np.bincount(i, weights=np.einsum("ij,ij->i", n[i] - n[j], gw), minlength=len(x))
    tangential = xij - n[i] * np.einsum("ij,ij->i", xij, n[i])[:, None]
    den = np.bincount(i, weights=np.einsum("ij,ij->i", tangential, gw), minlength=len(x))
    div = np.divide(2.0 * num, den, out=np.zeros(len(x)), where=den != 0.0)
    return on, np.where(on, np.clip(-div, -kmax, kmax), 0.0)


def surface_stats(frame, params, region):
    h = params["discretisation"]["support_radius"]
    s = params["discretisation"]["spacing"]
    rho0 = params.get("fluid", {}).get("rest_density", 1000.0)
    st = params.get("surface_tension", {})
    x = np.asarray(frame["positions"], float)
    on, kappa = surface_curvature(x, rho0 * s**3 / np.asarray(frame["density"], float), h, st.get("threshold"),
                                  st.get("max_curvature"), sph_kernels.kernel_of(params))
    k = np.abs(kappa[on & in_box(x, *region)])
    return {"surface_count": int(k.size), "mean_abs_curvature": float(k.mean()) if k.size else math.nan,
            "p95_abs_curvature": float(np.percentile(k, 95)) if k.size else math.nan}


def run_series(path, frames):
    """The wake summary's rows of the frames `frames` (indices), as wake_summary.run_series made
    them."""
    run = read_run(path)
    p = run.parameters
    h, s = p["discretisation"]["support_radius"], p["discretisation"]["spacing"]
    rho0 = p["fluid"]["rest_density"]
    axis = flow_direction(p)
    steps = run.steps
    alive = steps.get("filaments_alive", 0 * steps["step"]) + steps.get("vortex_particles", 0 * steps["step"])
    rows = []
    for k in frames:
        fr = run.frame(k)
        if "wake_region_min" not in fr:
            continue
        lo, hi = np.asarray(fr["wake_region_min"], float), np.asarray(fr["wake_region_max"], float)
        x = np.asarray(fr["positions"], float)
        inside = in_box(x, lo, hi)
        if not inside.any():
            continue
        centre = 0.5 * (lo + hi)
        centre[2] = float(np.median(x[inside, 2]))
        width = 0.5 * float(np.max((hi - lo)[np.abs(axis) < 0.5]))
        row = frame_metrics(fr, h, rho0 * s**3, (lo, hi), centre, axis, (0.0, width), sph_kernels.kernel_of(p))
        row.update(surface_stats(fr, p, (lo, hi)))
        at = np.searchsorted(steps["step"], fr.get("step", 0))
        row["elements_alive"] = float(alive[min(at, len(alive) - 1)]) if len(alive) else 0.0
        rows.append(row)
    return rows


def collect(path, skip=0.3):
    """(times (T,), probe velocities (T, Q, 3) in the order y/D-major as near_wake's probes,
    surface elevation (T, C)) of the frames after `skip` of the run."""
    run = read_run(path)
    with h5py.File(run.path, "r") as f:
        times = np.array([float(f["frames"][n].attrs["time"]) for n in run.frame_names])
        boundary_positions, body_ids = f["boundary/positions"][()], f["boundary/body"][()]
    body = body_of(run, run.frame(0), boundary_positions, body_ids)
    keep = [i for i, t in enumerate(times) if t >= skip * times.max()]
    spacing = float(run.parameters["discretisation"]["spacing"])
    radius = 1.5 * spacing
    d, e = body.width, body.flow
    lateral = np.cross([0.0, 0.0, 1.0], e)
    offsets = [(xd, yd) for yd in PROBE_Y_OVER_D for xd in PROBE_X_OVER_D]
    ch = run.parameters.get("channel")
    buffer_x = float(ch["outflow_x"]) - float(ch.get("buffer_length", 1.0)) if ch and "outflow_x" in ch else math.inf
    vel = np.full((len(keep), len(offsets), 3), np.nan)
    x0, x1 = SURFACE_BOX_X_OVER_D
    along = np.arange(x0 * d, x1 * d, spacing) + 0.5 * spacing
    half = SURFACE_BOX_HALF_WIDTH_OVER_D * d
    across = np.arange(-half, half, spacing) + 0.5 * spacing
    elevation = np.full((len(keep), len(along) * len(across)), np.nan)
    for k, i in enumerate(keep):
        fr = run.frame(i)
        x, v = fr["positions"], fr["velocities"]
        centre, body_v = body.centre, np.zeros(3)
        if body.moving:
            bp, bv = fr["boundary_positions"], fr["boundary_velocities"]
            mine = body_ids == 1
            centre = 0.5 * (bp[mine].min(axis=0) + bp[mine].max(axis=0))[:2]
            body_v = bv[mine].mean(axis=0)
        rel = v - body_v
        tree = cKDTree(x)
        for q, (xd, yd) in enumerate(offsets):
            point = np.array([*(centre + xd * d * e[:2] + yd * d * lateral[:2]), body.depth])
            if point[0] + radius >= buffer_x:
                continue
            idx = tree.query_ball_point(point, radius)
            if idx:
                u = rel[idx].mean(axis=0)
                vel[k, q] = [u @ e, u @ lateral, u[2]]
        s = x[:, :2] - centre
        a = (s @ e[:2] - along[0] + 0.5 * spacing) / spacing
        b = (s @ lateral[:2] - across[0] + 0.5 * spacing) / spacing
        ok = (a >= 0) & (a < len(along)) & (b >= 0) & (b < len(across))
        col = a[ok].astype(int) * len(across) + b[ok].astype(int)
        top = np.full(len(along) * len(across), -np.inf)
        np.maximum.at(top, col, x[ok, 2])
        elevation[k] = np.where(np.isfinite(top), top, np.nan)
    with np.errstate(invalid="ignore"):
        elevation = elevation - np.nanmean(elevation, axis=0)
    return times[keep], vel, elevation
