"""Power spectra of sampled records and their peaks, for the near-wake statistics
(analysis/near_wake.py): Hann window, one-sided power, the peak refined between bins."""
from __future__ import annotations

import math

import numpy as np


def spectrum(t: np.ndarray, y: np.ndarray):
    """One-sided power spectrum of y(t) on a uniform time grid, mean removed, Hann window.
    Returns (frequencies Hz, power); NaN samples are filled by linear interpolation."""
    ok = np.isfinite(y)
    if ok.sum() < 4:
        return np.array([]), np.array([])
    y = np.interp(t, t[ok], y[ok])
    dt = float(np.median(np.diff(t)))
    w = np.hanning(len(y))
    f = np.fft.rfftfreq(len(y), dt)
    p = np.abs(np.fft.rfft((y - y.mean()) * w)) ** 2 / (w**2).sum() * dt
    return f, p


def summed_spectrum(t: np.ndarray, series) -> tuple:
    """(frequencies, power summed over `series`) for series sampled at t; series with fewer than
    four finite samples are left out; (None, None) if none is left."""
    f, total = None, None
    for y in series:
        fy, p = spectrum(t, y)
        if len(fy) == 0:
            continue
        f, total = fy, p if total is None else total + p
    return f, total


def spectral_peak(f: np.ndarray, p: np.ndarray, lowest: float) -> float:
    """Frequency of the largest power at f >= lowest, refined by a parabola through the log power
    of the peak bin and its neighbours (exact for a Gaussian peak; for a Hann-windowed sine the
    error is a few percent of a bin); NaN if no bin qualifies (or the record is flat)."""
    band = np.nonzero(f >= lowest)[0]
    if len(band) == 0 or not np.any(p[band] > 0):
        return math.nan
    k = band[np.argmax(p[band])]
    if 0 < k < len(p) - 1 and p[k - 1] > 0 and p[k + 1] > 0 and p[k] > 0:
        a, b, c = np.log(p[k - 1]), np.log(p[k]), np.log(p[k + 1])
        curvature = a - 2 * b + c
        shift = 0.5 * (a - c) / curvature if curvature < 0 else 0.0
        return float(f[k] + shift * (f[1] - f[0]))
    return float(f[k])


def peak_frequency(t, y) -> float:
    """Spectral peak of y(t) above the lowest resolved frequency (2 / record length); NaN if
    none."""
    f, p = spectrum(t, y)
    if len(f) < 4:
        return math.nan
    return spectral_peak(f, p, 2.0 / (t[-1] - t[0]))
