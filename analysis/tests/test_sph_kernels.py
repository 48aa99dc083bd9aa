"""The analysis' kernels (analysis/sph_kernels.py) against closed forms, and the analysis run with
the kernel a run recorded: curvature of a sphere and a plane, vorticity of linear fields with
Wendland C2 (the cubic spline's cases are in test_surface_metrics.py and test_wake_metrics.py)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from analysis import sph_kernels
from analysis import surface_metrics as sm
from analysis import wake_metrics as wm
from analysis.tests.synthetic_runs import shell_ball

S, H = 0.05, 0.1  # spacing and support radius (h = 2 s, as the scenes)


@pytest.mark.parametrize("shape", sph_kernels.SHAPES)
def test_kernel_integrates_to_one_and_its_gradient_is_its_derivative(shape):
    r = np.linspace(0.0, H, 20001)
    w = sph_kernels.value(r, H, shape)
    assert 4.0 * math.pi * np.trapz(w * r**2, r) == pytest.approx(1.0, abs=1e-7)
    assert sph_kernels.value(np.array([H, 1.5 * H]), H, shape).tolist() == [0.0, 0.0]
    inner = r[1:-1]
    fd = (sph_kernels.value(inner + 1e-7 * H, H, shape) - sph_kernels.value(inner - 1e-7 * H, H, shape)) / (2e-7 * H)
    np.testing.assert_allclose(sph_kernels.grad_factor(inner, H, shape) * inner, fd,
                               atol=1e-6 * sph_kernels.value(0.0, H, shape) / H)


def test_closed_form_values_match_the_solver():
    # solvers/core/smoothing_kernel.h: W(0) = 8 / (pi h^3) and 21 / (2 pi h^3); dW/dr / r at 0 is
    # -12 and -20 times W(0) / h^2 (SmoothingKernel.ClosedFormValues checks the same numbers).
    h3 = H**3
    assert sph_kernels.value(0.0, H) == pytest.approx(8.0 / (math.pi * h3))
    assert sph_kernels.value(0.0, H, "wendland_c2") == pytest.approx(21.0 / (2.0 * math.pi * h3))
    assert sph_kernels.value(0.5 * H, H, "wendland_c2") == pytest.approx(21.0 / (2.0 * math.pi * h3) * 3 / 16)
    assert sph_kernels.grad_factor(0.0, H) == pytest.approx(-12.0 * 8.0 / (math.pi * h3 * H**2))
    assert sph_kernels.grad_factor(0.0, H, "wendland_c2") == pytest.approx(-20.0 * 21.0 / (2 * math.pi * h3 * H**2))


def test_kernel_of_reads_the_recorded_choice():
    assert sph_kernels.kernel_of({"discretisation": {"support_radius": H}}) == "cubic_spline"
    assert sph_kernels.kernel_of({"discretisation": {"kernel": "wendland_c2"}}) == "wendland_c2"
    with pytest.raises(ValueError, match="discretisation.kernel"):
        sph_kernels.kernel_of({"discretisation": {"kernel": "gaussian"}})


def test_wendland_curvature_of_a_sphere_and_a_plane():
    radius = 8 * S
    x = shell_ball(radius, S)
    on, n, kappa = sm.surface_curvature(x, S**3, H, kernel="wendland_c2")
    outer = np.linalg.norm(x, axis=1) > radius - S
    assert np.all(on[outer])
    # Measured 1.077 of 2/R at R = 8 spacings (the cubic spline: 1.076).
    assert kappa[outer].mean() / (2.0 / radius) == pytest.approx(1.0, abs=0.10)
    radial = x[outer] / np.linalg.norm(x[outer], axis=1)[:, None]
    assert np.all(np.einsum("ij,ij->i", n[outer], radial) < -0.9)


def test_surface_stats_use_the_runs_kernel():
    x = shell_ball(8 * S, S)
    frame = {"positions": x}
    params = {"discretisation": {"support_radius": H, "spacing": S, "kernel": "wendland_c2"}}
    _, _, kappa_w = sm.surface_curvature(x, S**3, H, kernel="wendland_c2")
    on_c, _, kappa_c = sm.surface_curvature(x, S**3, H)
    got = sm.surface_stats(frame, params)
    on_w = sm.surface_curvature(x, S**3, H, kernel="wendland_c2")[0]
    assert got["surface_count"] == on_w.sum()
    assert got["mean_abs_curvature"] == pytest.approx(np.abs(kappa_w[on_w]).mean())
    # The two kernels measure different curvatures on the same particles: the choice is read.
    assert abs(np.abs(kappa_w[on_w]).mean() - np.abs(kappa_c[on_c]).mean()) > 1e-6


def test_wendland_vorticity_of_linear_fields_is_exact():
    g = (np.arange(12) + 0.5) * S
    x = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
    vol = np.full(len(x), S**3)
    omega = np.array([0.3, -0.7, 1.1])
    w = wm.vorticity(x, np.cross(omega, x - x.mean(axis=0)), vol, H, "wendland_c2")
    np.testing.assert_allclose(w, np.broadcast_to(2 * omega, w.shape), atol=1e-9)
