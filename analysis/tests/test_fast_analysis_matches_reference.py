"""The fast wake summary (one pass over the frames, pair sums by bincount on the liquid near Cv,
vectorised probe sums over all frames) gives the numbers of the slow reference
(analysis/tests/slow_reference.py, the code as it was) to round-off, on synthetic runs of a
channel past a cylinder and of a towed cylinder, and on the same random particle sets."""
from __future__ import annotations

import numpy as np
import pytest

from analysis import near_wake, wake_metrics
from analysis import surface_metrics
from analysis import wake_summary as ws
from analysis.tests import slow_reference as ref
from analysis.tests.synthetic_runs import shell_ball, write_scene_run
from analysis.tests.test_near_wake import write_wake


def _close(a, b, scale):
    np.testing.assert_allclose(a, b, rtol=1e-10, atol=1e-12 * scale)


@pytest.mark.parametrize("kernel", ["cubic_spline", "wendland_c2"])
def test_velocity_gradient_equals_the_pair_by_pair_sum(kernel):
    rng = np.random.default_rng(5)
    x = shell_ball(1.0, 0.1) + rng.normal(0.0, 0.01, (1, 3))
    v = np.column_stack([np.sin(3 * x[:, 1]), x[:, 0] * x[:, 2], np.cos(x[:, 0])]) + rng.normal(0, 0.1, x.shape)
    vol = rng.uniform(0.9e-3, 1.1e-3, len(x))
    new, old = wake_metrics.velocity_gradient(x, v, vol, 0.2, kernel), ref.velocity_gradient(x, v, vol, 0.2, kernel)
    _close(new, old, np.abs(old).max())


def test_surface_curvature_equals_the_reference():
    x = shell_ball(1.0, 0.1)
    vol = np.full(len(x), 1e-3)
    on, _, kappa = surface_metrics.surface_curvature(x, vol, 0.2)
    on_ref, kappa_ref = ref.surface_curvature(x, vol, 0.2, None, None, "cubic_spline")
    assert np.array_equal(on, on_ref)
    _close(kappa, kappa_ref, np.abs(kappa_ref).max())


@pytest.mark.parametrize("variant,moving", [("filament", False), ("vortex_particle", False), ("wcsph", True)])
def test_wake_summary_rows_equal_the_reference(tmp_path, variant, moving):
    path = write_scene_run(tmp_path / f"cylinder_static_quick_{variant}.h5", variant, frames=5, moving=moving)
    new = ws.run_series(path)
    old = ref.run_series(path, ws.sampled_frames(5, ws.MAX_FRAMES))
    assert len(new) == len(old) == 5
    for a, b in zip(new, old):
        assert set(b) <= set(a)
        for key in b:
            _close(a[key], b[key], max(abs(b[key]), 1.0))


@pytest.mark.parametrize("moving", [False, True])
def test_near_wake_samples_equal_the_reference(tmp_path, moving):
    path = write_wake(tmp_path / "wake.h5", seconds=6.0, moving=moving)
    nw = near_wake.collect(path, skip=0.3)
    times, vel, elevation = ref.collect(path, skip=0.3)
    np.testing.assert_array_equal(nw.probes[0].time, times)
    new = np.stack([p.velocity for p in nw.probes], axis=1)
    assert np.array_equal(np.isnan(new), np.isnan(vel))
    _close(new, vel, 1.0)
    np.testing.assert_allclose(nw.surface_elevation, elevation, rtol=0, atol=1e-12)
