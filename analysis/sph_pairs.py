"""The neighbour pairs of a particle set and their pair sums, shared by the analysis' SPH
operators (wake_metrics.velocity_gradient, surface_metrics.surface_curvature), so that a frame's
neighbours are searched (scipy's cKDTree) and its kernel gradients evaluated once for all of them.

Each unordered pair is held once; a sum over the ordered pairs of a term that is the same seen
from both ends (up to the weight) is two bincounts, one per end; np.add.at is far slower."""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from analysis import sph_kernels


class NeighbourPairs:
    """Pairs i < j with |x_i - x_j| <= h: i, j (P,), x_ij = x_i - x_j as three contiguous (P,)
    components (strided (P, 3) columns cost more than the sums), r2 = |x_ij|^2 and the kernel's
    grad factor f (grad_i W_ij = x_ij f; analysis/sph_kernels.py)."""

    def __init__(self, x, h: float, kernel: str = "cubic_spline"):
        x = np.asarray(x, float)
        p = cKDTree(x).query_pairs(h, output_type="ndarray")
        self.n, self.h, self.kernel = len(x), h, kernel
        self.i, self.j = p[:, 0].astype(np.intp), p[:, 1].astype(np.intp)
        xt = np.ascontiguousarray(x.T)
        self.xij = [xt[a][self.i] - xt[a][self.j] for a in range(3)]
        self.r2 = self.xij[0] ** 2 + self.xij[1] ** 2 + self.xij[2] ** 2
        self.f = sph_kernels.grad_factor(np.sqrt(self.r2), h, kernel)
        self._buffer = np.empty(len(self.i))

    def gather(self, values, end: str):
        """values (n,) or (n, k) at the pairs' i or j end, by component: a list of (P,) arrays."""
        idx = self.i if end == "i" else self.j
        values = np.asarray(values, float)
        if values.ndim == 1:
            return values[idx]
        vt = np.ascontiguousarray(values.T)
        return [c[idx] for c in vt]

    def sum_ends(self, term, weight_i, weight_j, sign_j: float = 1.0) -> np.ndarray:
        """out[k] = sum over pairs with i = k of term weight_j + sign_j x the sum over pairs with
        j = k of term weight_i, (n,)."""
        buf = self._buffer
        np.multiply(term, weight_j, out=buf)
        out = np.bincount(self.i, weights=buf, minlength=self.n)
        np.multiply(term, weight_i, out=buf)
        other = np.bincount(self.j, weights=buf, minlength=self.n)
        return out + other if sign_j > 0 else out - other
