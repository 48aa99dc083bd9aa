"""Confidence intervals of time-series statistics by batch means: the record is cut into BATCHES
segments of equal length, the statistic is computed on each, and the half-width is
t(0.975, B - 1) s / sqrt(B) with s the segments' standard deviation (B the segments with a finite
value). The value reported beside it is the statistic of the whole record. The segments are
treated as independent, which holds when each is long against the record's correlation time (a
shedding period): with four segments of an 11 s record at 0.6 Hz each holds 1.7 periods, so the
interval says how far one realisation's number can be trusted, no more."""
from __future__ import annotations

import math

import numpy as np
from scipy.special import stdtrit  # Student's t quantile; scipy.stats takes longer to import

BATCHES = 4
CONFIDENCE = 0.95


def segments(n: int, batches: int = BATCHES) -> list[slice]:
    """`batches` consecutive slices of equal length (to one sample) covering range(n)."""
    edges = np.round(np.linspace(0, n, batches + 1)).astype(int)
    return [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:])]


def half_width(values, confidence: float = CONFIDENCE) -> float:
    """t s / sqrt(B) of the finite `values`; NaN with fewer than two."""
    v = np.asarray([x for x in values if np.isfinite(x)], float)
    if len(v) < 2:
        return math.nan
    return float(stdtrit(len(v) - 1, 0.5 + 0.5 * confidence) * v.std(ddof=1) / math.sqrt(len(v)))


def interval(statistic, n: int, batches: int = BATCHES) -> tuple[float, float]:
    """(statistic(slice over all n samples), half-width from the statistic of each segment)."""
    whole = statistic(slice(0, n))
    parts = [statistic(s) for s in segments(n, batches)] if n >= 2 * batches else []
    return float(whole), half_width(parts)
