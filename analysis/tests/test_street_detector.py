"""The street detector (analysis/street_detector.py) on near wakes built in memory with known
answers: a strong narrow-band centreline oscillation sheds, at its frequency; the same record
with the oscillation as the overlay u' only does not shed in the liquid part; broadband noise of
the same strength, a weak oscillation, and a record of fewer than five periods are rejected, each
for its own reason."""
from __future__ import annotations

import math

import numpy as np
import pytest

from analysis import street_detector
from analysis.near_wake_probes import PROBE_X_OVER_D, PROBE_Y_OVER_D, Body, NearWake, ProbeSeries

D, U = 1.0, 1.5


def wake(amplitude, frequency, noise, seconds=40.0, as_overlay=False, seed=3):
    """Probes whose cross-flow velocity is amplitude sin(2 pi f t) + Gaussian noise (m/s)."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, seconds, 0.1)
    probes = []
    for x in PROBE_X_OVER_D:
        for y in PROBE_Y_OVER_D:
            street = np.zeros((len(t), 3))
            street[:, 1] = amplitude * np.sin(2 * np.pi * frequency * (t - 0.2 * x))
            v = np.zeros((len(t), 3))
            v[:, 0] = 0.8 * U
            v[:, 1] = noise * rng.standard_normal(len(t))
            if as_overlay:
                probes.append(ProbeSeries(x, y, t, v + street, overlay=street, liquid=v))
            else:
                probes.append(ProbeSeries(x, y, t, v + street))
    body = Body(np.zeros(2), D, np.array([1.0, 0.0, 0.0]), U, 0.75, False)
    return NearWake(body, 300.0, probes, nominal_reynolds=1500.0, has_overlay=as_overlay)


F = 0.21 * U / D  # St 0.21


def test_a_strong_narrow_band_street_sheds_at_its_frequency():
    d = street_detector.detect(wake(0.3 * U, F, 0.02 * U))
    assert d["sheds"], d["reason"]
    assert abs(d["strouhal"] - 0.21) < 0.01
    assert abs(d["v_rms"] - 0.3 / math.sqrt(2)) < 0.01


def test_an_overlay_street_is_not_the_liquids():
    w = wake(0.3 * U, F, 0.02 * U, as_overlay=True)
    assert street_detector.detect(w, "total")["sheds"]
    liquid = street_detector.detect(w, "liquid")
    assert not liquid["sheds"] and "v'_rms" in liquid["reason"]


def test_broadband_noise_of_street_strength_is_rejected():
    d = street_detector.detect(wake(0.0, F, 0.2 * U))
    assert d["v_rms"] > street_detector.STREET_V_RMS
    assert not d["sheds"] and "peak share" in d["reason"], d


def test_a_weak_oscillation_is_rejected():
    d = street_detector.detect(wake(0.05 * U, F, 0.01 * U))
    assert not d["sheds"] and "v'_rms" in d["reason"] and math.isnan(d["strouhal"])


def test_fewer_than_five_periods_are_rejected():
    d = street_detector.detect(wake(0.3 * U, F, 0.02 * U, seconds=12.0))
    assert not d["sheds"] and "periods" in d["reason"], d


def test_the_report_withholds_the_st_of_a_run_without_a_street():
    from analysis.near_wake import summary
    from analysis.near_wake_report import street_gated

    noise = wake(0.0, F, 0.2 * U)
    s = summary(noise, "total")
    assert math.isfinite(s["strouhal"])  # the spectrum has a highest peak, as noise does
    gated = street_gated(noise, s)
    assert math.isnan(gated["strouhal"]) and gated["strouhal_note"].startswith("no street")
    street = wake(0.3 * U, F, 0.02 * U)
    assert street_gated(street, summary(street, "total"))["strouhal"] == pytest.approx(0.21, abs=0.01)
