"""Statistics over realisations (analysis/realisations.py): grouping by the `_seed<k>` suffix,
and the mean and t half-width over runs with known values (three runs at 0.04, 0.2, 0.36: mean
0.2, half-width t(0.975, 2) x 0.16 / sqrt 3 = 0.397), on in-memory near wakes whose v'_rms is
known in closed form."""
from __future__ import annotations

import math

import pytest

from analysis import realisations
from analysis.tests.test_street_detector import F, U, wake


def test_runs_are_grouped_by_their_name_less_the_seed():
    g = realisations.groups(["a/x_filament_seed2.h5", "a/x_filament_seed1.h5", "a/x_wcsph_seed1.h5",
                             "a/x_wcsph.h5"])
    assert {k: [p.name for p in v] for k, v in g.items()} == {
        "x_filament": ["x_filament_seed1.h5", "x_filament_seed2.h5"],
        "x_wcsph": ["x_wcsph.h5", "x_wcsph_seed1.h5"]}


def test_mean_and_half_width_over_runs():
    per_run = [realisations.run_statistics(wake(a * math.sqrt(2) * U, F, 0.0, seed=k))
               for k, a in enumerate((0.04, 0.2, 0.36))]
    for r, a in zip(per_run, (0.04, 0.2, 0.36)):
        assert r["total v'/U x/D 1-3"] == pytest.approx(a, rel=0.02)
    mean, hw, n = realisations.over_realisations(per_run)["total v'/U x/D 1-3"]
    assert n == 3 and mean == pytest.approx(0.2, rel=0.02)
    assert hw == pytest.approx(4.302653 * 0.16 / math.sqrt(3), rel=0.03)
    street = realisations.over_realisations(per_run)["liquid street"]
    assert street[0] == pytest.approx(2 / 3)  # 0.04 U is too weak a street, 0.2 and 0.36 shed
