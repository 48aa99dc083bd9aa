"""The near wake split into the overlay u' and the liquid's SPH part v - u': a synthetic run whose
liquid is the closed-form wake of test_near_wake.py plus an overlay known in closed form, u' =
(C0, B sin(2 pi f_o t), 0) behind the body, written as `induced_velocity` and added to the
velocity. The overlay part must be u' itself, the liquid part the same run's wake without the
overlay, the total their sum; a run without u' has an overlay of zeros and a liquid part equal to
its total; and the report's columns say which part they show."""
from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from analysis import near_wake
from analysis.near_wake_report import near_wake_report
from analysis.tests.test_near_wake import A, D, ST, U, write_wake

C0, B, ST_OVERLAY = -0.1, 0.2, 0.3
F_OVERLAY = ST_OVERLAY * U / D


def overlay(behind, t):
    u = np.zeros((len(behind), 3))
    u[:, 0] = C0 * (behind > 0)
    u[:, 1] = B * np.sin(2 * np.pi * F_OVERLAY * t) * (behind > 0)
    return u


@pytest.fixture(scope="module", params=[False, True], ids=["channel", "towed"])
def runs(request, tmp_path_factory):
    folder = tmp_path_factory.mktemp("parts")
    plain = write_wake(folder / "plain.h5", moving=request.param)
    split = write_wake(folder / "split.h5", moving=request.param, overlay=overlay)
    return near_wake.collect(plain, skip=0.0), near_wake.collect(split, skip=0.0), (plain, split)


def test_the_split_is_exact(runs):
    plain, split, _ = runs
    assert split.has_overlay and not plain.has_overlay
    for p0, p1 in zip(plain.probes + plain.profile, split.probes + split.profile):
        expected = np.column_stack([np.full(len(p1.time), C0), B * np.sin(2 * np.pi * F_OVERLAY * p1.time),
                                    np.zeros(len(p1.time))])
        np.testing.assert_allclose(p1.overlay, expected, rtol=0, atol=1e-14)
        np.testing.assert_allclose(p1.liquid, p0.velocity, rtol=0, atol=1e-13)
        np.testing.assert_allclose(p1.velocity, p1.liquid + p1.overlay, rtol=0, atol=1e-13)


def test_a_run_without_overlay_has_zero_overlay_and_liquid_equal_to_total(runs):
    plain = runs[0]
    for p in plain.probes + plain.profile:
        assert np.all(p.overlay[np.isfinite(p.velocity)] == 0.0)
        assert np.array_equal(p.liquid, p.velocity, equal_nan=True)
    s = near_wake.summary(plain, "overlay")
    assert math.isnan(s["strouhal"]) and s["strouhal_note"] == "no spectral peak"
    assert s["v_rms_2"] == 0.0 and s["recirculation_length"] == 0.0


def test_each_part_has_its_own_statistics(runs):
    split = runs[1]
    over, liquid, total = (near_wake.summary(split, p) for p in ("overlay", "liquid", "total"))
    assert over["strouhal"] == pytest.approx(ST_OVERLAY, abs=0.01)
    assert liquid["strouhal"] == pytest.approx(ST, abs=0.01)
    assert over["v_rms_2"] == pytest.approx(B / math.sqrt(2) / U, rel=0.02)
    assert liquid["v_rms_2"] == pytest.approx(A / math.sqrt(2) / U, rel=0.02)
    # Two sines at 6 and 9 periods in the record: nearly orthogonal, their powers add.
    assert total["v_rms_2"] == pytest.approx(math.hypot(A, B) / math.sqrt(2) / U, rel=0.02)
    assert over["mean_flow"]["u"] == pytest.approx(np.full(len(near_wake.MEAN_FLOW_X_OVER_D), C0 / U), abs=1e-14)
    np.testing.assert_allclose(total["mean_flow"]["u"], liquid["mean_flow"]["u"] + C0 / U, atol=1e-13)
    # The surface is the liquid's: one value whichever velocity is asked for.
    assert over["elevation_rms"] == liquid["elevation_rms"] == total["elevation_rms"]


def test_report_columns_name_the_part_they_show(runs, tmp_path):
    plain, split, (plain_path, split_path) = runs
    md = near_wake_report({"wcsph": plain_path, "filament": split_path}, tmp_path / "nw",
                          wakes={"wcsph": plain, "filament": split})
    with open(tmp_path / "nw.csv") as fh:
        table = list(csv.reader(fh))
    head = table[0]
    for label in ("total v", "overlay u'", "liquid v-u'"):
        assert f"St {label}" in head and f"v'rms/U x/D=2 {label}" in head and f"v'rms/U x/D=2 {label}" in md
    assert "surface rms /D (liquid)" in head
    row = {r[0]: r for r in table[1:]}["filament"]
    for part, label in near_wake.PART_LABELS.items():
        s = near_wake.summary(split, part)
        assert float(row[head.index(f"v'rms/U x/D=2 {label}")]) == s["v_rms_2"]
        assert float(row[head.index(f"v'rms/U x/D=2 {label} +-95%")]) == s["v_rms_2_hw"]
        assert float(row[head.index(f"St {label}")]) == s["strouhal"]
    wcsph = {r[0]: r for r in table[1:]}["wcsph"]
    assert float(wcsph[head.index("v'rms/U x/D=2 overlay u'")]) == 0.0
    with open(tmp_path / "nw_mean_flow.csv") as fh:
        flow = list(csv.reader(fh))
    assert flow[0][:2] == ["variant", "velocity"]
    assert [r[1] for r in flow[1:4]] == ["total v", "overlay u'", "liquid v-u'"]
    # The measured wakes close the table: their closure point (0.5 + L_r from the centre) and
    # minimum, beside the runs' recirculation length and min u/U.
    measured = {r[0]: r for r in flow if r[0].startswith("measured:")}
    assert len(measured) == 2
    parnaudeau = measured["measured: Parnaudeau et al. 2008, Re 3,900"]
    assert float(parnaudeau[flow[0].index("recirculation length x/D")]) == pytest.approx(2.01)
    assert float(parnaudeau[flow[0].index("min u/U")]) == -0.34
    assert "measured: Lourenco & Shih 1993, Re 3,900" in md
    assert (tmp_path / "nw.png").stat().st_size > 0 and (tmp_path / "nw_mean_flow_profile.csv").exists()
