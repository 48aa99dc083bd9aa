"""The mean flow on the wake centreline (analysis/near_wake_probes.py's profile probes at x/D
0.5-10, mid-depth): mean u/U per station, the recirculation length and the minimum u/U.

The recirculation length here is the first x/D (from the body's centre, as the stations) where
the centreline mean u/U crosses 0 going downstream, from negative to positive, placed linearly
between the two stations; 0 when the mean u/U is negative nowhere (no reverse flow), NaN when it
is still negative at the last station. Each comes with its batch-means interval
(analysis/batch_means.py)."""
from __future__ import annotations

import math

import numpy as np

from analysis.batch_means import interval


# Measured centreline mean flow behind a circular cylinder at Re 3,900, for the report beside the
# runs: (label, closure point x/D from the centre = 0.5 + L_r/D with L_r measured from the rear
# surface as the sources give it, min u/U). Lourenco & Shih 1993 (PIV), as compiled by
# Kravchenko & Moin 2000 (Phys. Fluids 12, 403-417): L_r/D 1.18 +- 0.05, U_min -0.24 +- 0.1;
# Parnaudeau, Carlier, Heitz & Lamballais 2008 (Phys. Fluids 20, 085101), PIV: L_r/D 1.51,
# U_min -0.34. The scenes' nominal Re differs (1,500 on the quick cylinder): a band to place a
# run in, as the ranking's PIV is.
MEASURED = (("measured: Lourenco & Shih 1993, Re 3,900", 0.5 + 1.18, -0.24),
            ("measured: Parnaudeau et al. 2008, Re 3,900", 0.5 + 1.51, -0.34))


def profile_means(nw, part: str, rows=slice(None)) -> tuple[np.ndarray, np.ndarray]:
    """(x/D (S,), time-mean u/U (S,), NaN where a station saw no liquid) over the samples `rows`."""
    x = np.array([p.x_over_d for p in nw.profile])
    u = np.array([_nanmean(p.part(part)[rows, 0]) for p in nw.profile]) / nw.body.speed
    return x, u


def _nanmean(a) -> float:
    a = a[np.isfinite(a)]
    return float(a.mean()) if len(a) else math.nan


def recirculation_length(x: np.ndarray, u: np.ndarray) -> float:
    """The first downstream zero crossing of u from below (linear between stations), 0 if u < 0
    nowhere, NaN if u is still negative at the last finite station."""
    ok = np.isfinite(u)
    x, u = x[ok], u[ok]
    if not len(u) or not np.any(u < 0):
        return 0.0
    for k in range(len(u) - 1):
        if u[k] < 0 <= u[k + 1]:
            return float(x[k] + (x[k + 1] - x[k]) * (-u[k]) / (u[k + 1] - u[k]))
    return math.nan


def minimum(x: np.ndarray, u: np.ndarray) -> tuple[float, float]:
    """(min u/U, its x/D) over the finite stations; (NaN, NaN) if none."""
    ok = np.isfinite(u)
    if not ok.any():
        return math.nan, math.nan
    k = int(np.argmin(np.where(ok, u, np.inf)))
    return float(u[k]), float(x[k])


def mean_flow(nw, part: str) -> dict:
    """Centreline profile with intervals and the recirculation length and minimum u/U with theirs,
    for the velocity `part` (analysis/near_wake_probes.PARTS)."""
    n = len(nw.profile[0].time) if nw.profile else 0
    if not n:
        return {"x_over_d": np.zeros(0), "u": np.zeros(0), "u_hw": np.zeros(0),
                "recirculation_length": math.nan, "recirculation_length_hw": math.nan,
                "min_u": math.nan, "min_u_hw": math.nan, "min_u_x_over_d": math.nan}
    x, u = profile_means(nw, part)
    hw = np.array([interval(lambda s, p=p: _nanmean(p.part(part)[s, 0]) / nw.body.speed, n)[1]
                   for p in nw.profile])
    length = interval(lambda s: recirculation_length(*profile_means(nw, part, s)), n)
    low = interval(lambda s: minimum(*profile_means(nw, part, s))[0], n)
    return {"x_over_d": x, "u": u, "u_hw": hw, "recirculation_length": length[0],
            "recirculation_length_hw": length[1], "min_u": low[0], "min_u_hw": low[1],
            "min_u_x_over_d": minimum(x, u)[1]}
