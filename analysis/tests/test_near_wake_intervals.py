"""Intervals and the centreline mean flow of the near-wake report against known answers: batch
means of a record whose segments are known, the coverage of the interval on independent noise,
and a synthetic wake whose centreline mean u/U is linear through zero at x/D = 1.3."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import t as student_t

from analysis import batch_means, mean_flow, near_wake
from analysis.tests.test_near_wake import U, write_wake

CROSSING = 1.3  # x/D where the synthetic mean u/U turns positive


def test_batch_means_of_known_segments():
    y = np.repeat([1.0, 2.0, 3.0, 4.0], 25)
    value, hw = batch_means.interval(lambda s: float(y[s].mean()), len(y))
    assert value == 2.5
    assert hw == pytest.approx(student_t.ppf(0.975, 3) * np.std([1, 2, 3, 4], ddof=1) / 2.0, rel=1e-12)
    lengths = [s.stop - s.start for s in batch_means.segments(10, 4)]
    assert sum(lengths) == 10 and max(lengths) - min(lengths) == 1
    assert math.isnan(batch_means.interval(lambda s: 1.0, 5)[1])  # too short to cut into four


def test_interval_covers_the_mean_of_independent_noise_95_times_in_100():
    rng = np.random.default_rng(11)
    trials = 2000
    covered = 0
    for _ in range(trials):
        y = rng.normal(0.0, 1.0, 200)
        value, hw = batch_means.interval(lambda s: float(y[s].mean()), len(y))
        covered += abs(value) <= hw
    assert 0.93 <= covered / trials <= 0.97


@pytest.fixture(scope="module")
def linear_wake(tmp_path_factory):
    path = write_wake(tmp_path_factory.mktemp("mf") / "linear.h5", seconds=6.0,
                      u_over_u=lambda x: np.clip(0.5 * (x - CROSSING), -1.0, 1.0))
    return near_wake.collect(path, skip=0.0)


def test_centreline_profile_recirculation_length_and_minimum(linear_wake):
    flow = mean_flow.mean_flow(linear_wake, "total")
    x = flow["x_over_d"]
    assert x[0] == 0.5 and x[-1] == 10.0
    linear = x <= 2.9  # the probes (1.5 spacings) stay inside the unclipped range
    # The lattice is symmetric about every station, so a probe's mean of a linear u is u there.
    np.testing.assert_allclose(flow["u"][linear], 0.5 * (x[linear] - CROSSING), rtol=0, atol=1e-12)
    assert flow["recirculation_length"] == pytest.approx(CROSSING, abs=1e-9)
    assert flow["min_u"] == pytest.approx(0.5 * (0.5 - CROSSING), abs=1e-12)
    assert flow["min_u_x_over_d"] == 0.5
    # A steady flow: every segment has the same mean, the intervals are empty.
    assert np.nanmax(flow["u_hw"]) < 1e-12 and flow["recirculation_length_hw"] < 1e-9
    s = near_wake.summary(linear_wake, "liquid")
    assert s["recirculation_length"] == flow["recirculation_length"] and s["min_u"] == flow["min_u"]


def test_recirculation_length_without_reverse_flow_and_without_its_end():
    x = np.array([0.5, 1.0, 1.5, 2.0])
    assert mean_flow.recirculation_length(x, np.array([0.1, 0.2, 0.3, 0.4])) == 0.0
    assert math.isnan(mean_flow.recirculation_length(x, np.array([-0.1, -0.2, -0.1, -0.05])))
    # Positive at the body, reverse flow further down, recovered by x/D = 2: the crossing back.
    assert mean_flow.recirculation_length(x, np.array([0.1, -0.2, -0.1, 0.1])) == pytest.approx(1.75)
    assert mean_flow.recirculation_length(x, np.array([np.nan, -0.2, 0.2, 0.3])) == pytest.approx(1.25)


def test_headline_intervals_are_the_batch_means_of_the_probe_record(tmp_path):
    nw = near_wake.collect(write_wake(tmp_path / "wake.h5"), skip=0.0)
    s = near_wake.summary(nw)
    v = next(p for p in nw.probes if p.x_over_d == 2.0 and p.y_over_d == 0.0).velocity[:, 1]
    per_segment = [np.std(v[seg]) / U for seg in batch_means.segments(len(v))]
    assert s["v_rms_2"] == pytest.approx(np.std(v) / U, rel=1e-12)
    assert s["v_rms_2_hw"] == pytest.approx(batch_means.half_width(per_segment), rel=1e-12)
    # The default wake is steady in u: its deficit has an empty interval, v'_rms a finite one.
    assert s["deficit_2_hw"] < 1e-12 and 0.0 < s["v_rms_2_hw"] < 0.2 * s["v_rms_2"]
    assert s["recirculation_length"] == 0.0  # no reverse flow in the default wake
    assert math.isfinite(s["elevation_rms_over_d_hw"])
