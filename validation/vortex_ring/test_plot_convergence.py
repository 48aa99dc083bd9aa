"""Quick checks of plot_convergence.py on a synthetic CSV with known orders (no C++ needed)."""

import importlib.util
import math
import pathlib

import pytest

_SPEC = importlib.util.spec_from_file_location(
    "plot_convergence", pathlib.Path(__file__).with_name("plot_convergence.py"))
plot_convergence = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(plot_convergence)


def synthetic_csv(order):
    """axis errors ~ N^-order; ring speeds U_N = U (1 - 50 N^-order) for delta/R = 0.1."""
    lines = ["case,delta_over_R,N,method,value,error,seconds"]
    for method in ("midpoint", "exact_segment"):
        for n in (16, 32, 64, 128, 256, 512, 1024):
            e = 3.0 * n ** -order
            lines.append(f"axis,0.1,{n},{method},{e:.12e},{e:.12e},{1e-7 * n:.6e}")
            u = 0.27 * (1.0 - 50.0 * n ** -order)
            lines.append(f"self_speed,0.1,{n},{method},{u:.12e},{u / 0.27 - 1:.12e},"
                         f"{1e-9 * n * n:.6e}")
    return "\n".join(lines) + "\n"


def test_observed_orders_recover_the_synthetic_order():
    series = plot_convergence.group_series(plot_convergence.read_rows(synthetic_csv(2.0)))
    for (case, _, _), rows in series.items():
        orders = [p for p in plot_convergence.observed_orders(case, rows) if p is not None]
        assert orders, case
        assert all(math.isclose(p, 2.0, abs_tol=1e-6) for p in orders), (case, orders)


@pytest.mark.parametrize("order, expected_rc", [(2.0, 0), (1.0, 1)])
def test_check_flags_wrong_order_and_writes_png(tmp_path, order, expected_rc):
    csv_path = tmp_path / "ring.csv"
    csv_path.write_text(synthetic_csv(order))
    png = tmp_path / "ring.png"
    rc = plot_convergence.main(["--csv", str(csv_path), "--png", str(png), "--check"])
    assert rc == expected_rc
    assert png.stat().st_size > 1000
