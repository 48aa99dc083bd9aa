"""Does a run's liquid shed a street? A detector on the near-wake probes (analysis/near_wake.py)
that scores what a wake variant does not prescribe: the velocity part it is given (by default the
liquid's own SPH part v - u', never the synthesised overlay u', which a shedding mode sets).

A street is a coherent oscillation of the cross-flow velocity on the wake centreline, clearly
above the particle noise of the liquid. Three conditions:
- strength: the mean centreline v'_rms/U over x/D = 1, 1.5, 2 and 3 is at least STREET_V_RMS
  (0.06, 1.5x the particle noise of plain WCSPH on the quick cylinder, 0.040 there; a developed
  laminar street carries several tenths of U, so a weak street passes too, and the
  strength is reported beside the verdict);
- coherence: at least STREET_PEAK_SHARE (0.35) of the centreline v' power above the lowest
  resolved frequency lies within +-20 % of the spectral peak (plain WCSPH's noise: 0.22; a
  street's: 0.5-0.9);
- length: the record holds at least MIN_PERIODS periods of the peak frequency.
The measured values behind the thresholds are in docs/validation.md ("Street detector").
Only a run that passes all three has a Strouhal number here; otherwise `strouhal` is NaN and
`reason` says which condition failed.

    /usr/bin/python3 -m analysis.street_detector RUN.h5 [--part liquid] [--skip 0.3]
"""
from __future__ import annotations

import argparse
import math

import numpy as np

from analysis import near_wake
from analysis.spectra import spectral_peak

STREET_V_RMS = 0.06
STREET_PEAK_SHARE = 0.35
PEAK_BAND = 0.2  # relative half-width of the band around the peak counted as the street's
STRENGTH_PROBES = (1.0, 1.5, 2.0, 3.0)


def detect(nw, part: str = "liquid") -> dict:
    """The detector's measures and verdict for velocity `part` of the collected near wake `nw`:
    v_rms (mean centreline v'_rms/U over STRENGTH_PROBES), peak_hz, peak_share, periods, sheds
    (bool), strouhal (peak f D / U where it sheds, else NaN) and reason ('' where it sheds)."""
    rows = near_wake.centreline_v_rms(nw, part)
    v_rms = float(np.nanmean([rows[x] for x in STRENGTH_PROBES]))
    t = nw.probes[0].time
    record = float(t[-1] - t[0]) if len(t) > 1 else 0.0
    f, power = near_wake.centreline_spectrum(nw, part)
    peak, share = math.nan, 0.0
    if power is not None and record > 0:
        lowest = 2.0 / record
        peak = spectral_peak(f, power, lowest)
        above = f >= lowest
        total = float(power[above].sum())
        if math.isfinite(peak) and total > 0:
            near = above & (np.abs(f - peak) <= PEAK_BAND * peak)
            share = float(power[near].sum()) / total
    periods = peak * record if math.isfinite(peak) else 0.0
    reasons = []
    if not v_rms >= STREET_V_RMS:
        reasons.append(f"v'_rms/U {v_rms:.3f} < {STREET_V_RMS}")
    if not share >= STREET_PEAK_SHARE:
        reasons.append(f"peak share {share:.2f} < {STREET_PEAK_SHARE}")
    if not periods >= near_wake.MIN_PERIODS:
        reasons.append(f"{periods:.1f} periods < {near_wake.MIN_PERIODS:g}")
    sheds = not reasons
    return {"part": part, "v_rms": v_rms, "peak_hz": peak, "peak_share": share, "periods": periods,
            "sheds": sheds, "strouhal": peak * nw.body.width / nw.body.speed if sheds else math.nan,
            "reason": "; ".join(reasons)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--part", default="liquid", choices=near_wake.PARTS)
    ap.add_argument("--skip", type=float, default=0.3, help="fraction of the run left out (default 0.3)")
    a = ap.parse_args(argv)
    d = detect(near_wake.collect(a.run, a.skip), a.part)
    verdict = f"sheds, St {d['strouhal']:.3f}" if d["sheds"] else f"no street ({d['reason']})"
    print(f"{a.run} [{near_wake.PART_LABELS[a.part]}]: v'_rms/U {d['v_rms']:.3f}, peak "
          f"{d['peak_hz']:.3f} Hz holding {d['peak_share']:.2f} of the power, {d['periods']:.1f} "
          f"periods: {verdict}")


if __name__ == "__main__":
    main()
