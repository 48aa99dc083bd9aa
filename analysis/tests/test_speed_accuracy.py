"""analysis/speed_accuracy.py on synthetic runs with known errors and timings."""
from __future__ import annotations

import csv
import json

import h5py
import numpy as np
import pytest

from analysis import speed_accuracy as sa
from analysis.wake_results import median_stage_ms, read_run

COLUMNS = ("sph_solver", "collision_detection", "turbulent_wake_synthesis", "surface_tension")
RHO0, G = 1000.0, 9.81


def _write_run(path, params, frames, total_ms, dt=None, dt_cfl=None, status="completed", liquid=0):
    """A wcsph run in wake-run's layout: frames = list of (time, ids, positions, pressure)."""
    n = len(total_ms)
    with h5py.File(path, "w") as f:
        f.attrs.update({"variant": "wcsph", "scene_name": params["name"], "threads": 1, "status": status,
                        "initial_liquid_count": liquid})
        f.create_group("parameters").attrs["scene_json"] = json.dumps(params)
        f.create_group("pipeline").attrs["stage_columns"] = list(COLUMNS[:2])
        s = f.create_group("steps")
        s["step"] = np.arange(1, n + 1, dtype=float)
        s["time"] = np.cumsum(np.full(n, 1e-3))
        s["total_ms"] = np.asarray(total_ms, float)
        s["output_ms"] = np.zeros(n)
        for c in COLUMNS:
            s[c + "_ms"] = np.asarray(total_ms, float) if c == "sph_solver" else np.zeros(n)
        s["dt"] = np.full(n, 1e-3) if dt is None else np.asarray(dt)
        s["dt_cfl"] = np.full(n, 1e-3) if dt_cfl is None else np.asarray(dt_cfl)
        fr = f.create_group("frames")
        for k, (t, ids, x, p) in enumerate(frames):
            g = fr.create_group(f"{k:06d}")
            g.attrs["time"], g.attrs["step"] = t, k
            g["id"], g["positions"] = ids, x
            g["pressure"], g["velocities"] = p, np.zeros_like(x)
            g["density"] = np.full(len(ids), RHO0)
    return path


def _tank(spacing=0.1, nx=3, layers=5):
    """A lattice block nx x nx x layers; returns params, ids, positions and rho0 g depth per particle."""
    g = (np.arange(nx) + 0.5) * spacing
    z = (np.arange(layers) + 0.5) * spacing
    x = np.stack(np.meshgrid(g, g, z, indexing="ij"), -1).reshape(-1, 3)
    top = nx * spacing
    params = {"name": "hydrostatic_quick", "discretisation": {"spacing": spacing},
              "fluid": {"rest_density": RHO0, "gravity": [0.0, 0.0, -G]},
              "liquid_blocks": [{"min": [0, 0, 0], "max": [top, top, layers * spacing]}]}
    # (particles above + half its own) s^3 / A = (layers - l - 1/2) s for layer l: the lattice depth.
    depth = layers * spacing - x[:, 2]
    return params, np.arange(len(x), dtype=np.uint32), x, RHO0 * G * depth


def test_hydrostatic_layers_depth_is_the_lattice_depth():
    params, _, x, p = _tank()
    layer, count, depth = sa.hydrostatic_layers(x[:, 2], 0.1, 0.0, 0.3 * 0.3)
    assert np.all(count == 9)
    np.testing.assert_allclose(depth, [0.45, 0.35, 0.25, 0.15, 0.05], rtol=1e-12)
    np.testing.assert_allclose(RHO0 * G * depth[layer], p, rtol=1e-12)


@pytest.mark.parametrize("scale, expected", [(1.0, 0.0), (1.07, 0.07), (0.9, 0.1)])
def test_hydrostatic_error_of_exact_and_scaled_pressure(tmp_path, scale, expected):
    params, ids, x, p = _tank()
    # Rows written in reverse id order in the later frames: the error must follow particles by id.
    # Top two layers get junk (ignored); the first half of the run is a wrong transient (ignored).
    junk = np.where(x[:, 2] > 0.3, 1e6, 1.0)
    frames = [(0.0, ids, x, 3.0 * p), (0.5, ids, x, 3.0 * p)]
    frames += [(t, ids[::-1], x[::-1], (scale * p * junk)[::-1]) for t in (1.0, 1.5, 2.0)]
    run = sa.read_run(_write_run(tmp_path / "h.h5", params, frames, np.ones(20)))
    assert sa.hydrostatic_run_error(run) == pytest.approx(expected, abs=1e-12)


def test_hydrostatic_error_is_the_worst_layer_mean_over_frames():
    layer = np.array([0, 0, 1, 1, 2])
    count, depth = np.array([2.0, 2.0, 1.0]), np.array([0.3, 0.2, 0.1])
    exact = RHO0 * G * depth[layer]
    # layer 0: frames 1.1x and 1.3x -> mean ratio 1.2; layer 1: 0.95 -> 0.05; layer 2 skipped.
    p1 = exact * np.array([1.1, 1.1, 0.95, 0.95, 9.0])
    p2 = exact * np.array([1.3, 1.3, 0.95, 0.95, 9.0])
    assert sa.hydrostatic_error(layer, count, depth, [p1, p2], RHO0, G, skip_top=1) == pytest.approx(0.2)
    # only layers at least 0.25 deep: layer 0
    error = sa.hydrostatic_error(layer, count, depth, [p1, p2], RHO0, G, skip_top=0, min_depth=0.25)
    assert error == pytest.approx(0.2)
    # only layers at least 0.15 deep and below the top one: layers 0 and 1
    p3 = exact * np.array([1.0, 1.0, 0.7, 0.7, 9.0])
    assert sa.hydrostatic_error(layer, count, depth, [p3], RHO0, G, skip_top=1, min_depth=0.15) == pytest.approx(0.3)
    assert sa.hydrostatic_error(layer, count, depth, [p3], RHO0, G, skip_top=0, min_depth=0.25) == pytest.approx(0.0)
    with pytest.raises(ValueError):
        sa.hydrostatic_error(layer, count, depth, [p3], RHO0, G, skip_top=0, min_depth=1.0)


def test_front_error_on_shifted_fronts_with_offset_frame_times():
    t_ref = np.arange(0, 41) * 0.005 + 1e-4
    t = np.arange(0, 41) * 0.005 + 7e-4
    front = lambda t: 0.5 + 2.0 * t  # noqa: E731  (linear: interpolation is exact)
    err = sa.front_error(t, front(t) + 0.01 * (t > 0.1), t_ref, front(t_ref), 0.005, 0.5)
    assert err == pytest.approx(0.02, rel=1e-9)
    assert sa.front_error(t, front(t), t_ref, front(t_ref), 0.005, 0.5) == pytest.approx(0.0, abs=1e-12)


def _dam_run(path, cfl, shift, total_ms, dt_cfl_factor=1.0):
    params = {"name": "dam_break_quick", "time": {"cfl": cfl, "output_interval": 0.01},
              "liquid_blocks": [{"min": [0, 0, 0], "max": [0.5, 0.6, 0.5]}]}
    frames = []
    for k in range(11):
        t = 0.01 * k + 1e-4 * cfl
        x = np.array([[0.1, 0.1, 0.1], [0.5 + 3.0 * t + shift, 0.2, 0.05]])
        frames.append((t, np.arange(2, dtype=np.uint32), x, np.zeros(2)))
    n = len(total_ms)
    dt = np.full(n, 1e-3)
    dt_cfl = dt * np.where(np.arange(n) % 2 == 0, 1.0, dt_cfl_factor)
    return _write_run(path, params, frames, total_ms, dt=dt, dt_cfl=dt_cfl, liquid=2)


def test_cfl_rows_errors_costs_and_known_medians(tmp_path):
    k = np.arange(40)
    # total ms: 10 warm-up steps of 100 ms, then 1, 2, 3 repeating -> median 2 (x cfl factor)
    ms = lambda f: np.where(k < 10, 100.0, f * (1 + k % 3))  # noqa: E731
    paths = [_dam_run(tmp_path / "dam_break_quick_wcsph_cfl=0.1.h5", 0.1, 0.0, ms(4.0)),
             _dam_run(tmp_path / "dam_break_quick_wcsph_cfl=0.4.h5", 0.4, 0.025, ms(1.0), dt_cfl_factor=2.0)]
    rows, fractions = sa.cfl_rows(paths)
    ref, coarse = rows
    assert ref.is_reference and ref.value == 0.1 and ref.error == pytest.approx(0.0, abs=1e-12)
    assert coarse.error == pytest.approx(0.05, rel=1e-9)  # 0.025 m of L = 0.5 m
    assert ref.cost_ms == 8.0 and coarse.cost_ms == 2.0
    assert coarse.total_s == pytest.approx(np.sum(ms(1.0)) / 1e3)
    assert coarse.steps == 40
    assert fractions == {0.1: 1.0, 0.4: 0.5}
    text = sa.write_table(rows, tmp_path / "table")
    assert "| time step (cfl) | time.cfl | 0.4 | 2 | 40 | 2 | ms/step |" in text
    assert "0 (reference)" in text
    with open(tmp_path / "table.csv") as f:
        table = list(csv.DictReader(f))
    assert [r["cost_ms"] for r in table] == ["8", "2"]
    assert [r["error"] for r in table] == ["0 (reference)", "0.05"]


def test_runs_not_completed_are_left_out(tmp_path):
    params, ids, x, p = _tank()
    good = _write_run(tmp_path / "hydrostatic_quick_wcsph_spacing=0.1.h5", params,
                      [(0.0, ids, x, p), (1.0, ids, x, p)], np.full(20, 3.0), liquid=len(ids))
    bad = _write_run(tmp_path / "hydrostatic_quick_wcsph_spacing=0.05.h5", params,
                     [(0.0, ids, x, p)], np.full(20, 3.0), status="fault")
    rows = sa.spacing_rows([good, bad])
    assert len(rows) == 2 and all(r.value == 0.1 and r.size == 45 and r.error == 0.0 for r in rows)
    assert all(r.cost_ms == 3.0 and r.total_s == pytest.approx(0.06) for r in rows)


def test_singular_axis_error_and_numpy_midpoint_ring():
    pts = sa.ring_axis_points()
    exact = sa.singular_axis_velocity(1.0, 1.0, pts[:, 2])
    assert exact[64] == pytest.approx(0.5)  # centre: Gamma / (2R)
    u = np.column_stack([0 * exact, 0 * exact, 1.1 * exact])
    assert sa.axis_error_singular(u, pts) == pytest.approx(0.1)
    # A fine thin-core ring approaches the singular field; a thick core is off by ~1.5 (delta/R)^2.
    n = 2048
    a = 2 * np.pi * np.arange(n) / n
    nodes = np.column_stack([np.cos(a), np.sin(a), np.zeros(n)])
    assert sa.axis_error_singular(sa.midpoint_velocity(pts, nodes, 1.0, 1e-4), pts) < 1e-5
    thick = sa.axis_error_singular(sa.midpoint_velocity(pts, nodes, 1.0, 0.1), pts)
    assert 0.8 * 1.5e-2 < thick < 1.2 * 1.5e-2


def test_ring_rows_pick_cases_and_convert_seconds(tmp_path):
    conv = tmp_path / "ring_convergence.csv"
    conv.write_text("case,delta_over_R,N,method,value,error,seconds\n"
                    "axis,0.1,16,midpoint,1e-2,1e-2,2e-6\n"
                    "axis,0.1,32,midpoint,2.5e-3,2.5e-3,4e-6\n"
                    "self_speed,0.1,64,midpoint,0.5,-3e-3,1e-5\n"
                    "self_speed,0.01,64,exact_segment,0.5,-4e-1,1e-5\n")
    core = tmp_path / "ring_core.csv"
    core.write_text("delta_over_R,N,method,value,error,seconds\n0.2,32,midpoint,6e-2,6e-2,3e-6\n")
    rows = sa.ring_rows(conv, core)
    assert [(r.trade, r.size) for r in rows] == [("resolution axis (midpoint)", 16),
                                                 ("resolution axis (midpoint)", 32),
                                                 ("resolution ring speed (exact_segment)", 64),
                                                 ("core radius (midpoint)", 32)]
    assert rows[1].cost_ms == pytest.approx(4e-3) and rows[2].error == pytest.approx(0.4)
    assert rows[3].value == 0.2 and rows[3].error == pytest.approx(0.06)


def test_tree_rows_read_costs_errors_and_the_reference(tmp_path):
    tree = tmp_path / "tree.csv"
    tree.write_text("opening_angle,segments,points,relative_l2,seconds\n"
                    "0,7000,12000,0,2.5e-2\n0.5,7000,12000,3e-3,4e-3\n")
    rows = sa.tree_rows(tree)
    assert [(r.value, r.is_reference) for r in rows] == [(0.0, True), (0.5, False)]
    assert rows[1].cost_ms == pytest.approx(4.0) and rows[1].error == pytest.approx(3e-3)
    assert rows[1].size == 12000 and "7000 segments" in rows[1].error_against
    assert rows[0].cells()[8] == "0 (reference)"


def test_main_writes_table_and_a_plot_that_opens(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    params, ids, x, p = _tank()
    for s, scale in ((0.1, 1.2), (0.05, 1.05)):
        params = dict(params, discretisation={"spacing": 0.1})
        _write_run(runs / f"hydrostatic_quick_wcsph_spacing={s}.h5", params,
                   [(0.0, ids, x, p), (1.0, ids, x, scale * p)], np.full(20, 10 * s), liquid=len(ids))
    k = np.arange(20)
    _dam_run(runs / "dam_break_quick_wcsph_cfl=0.2.h5", 0.2, 0.0, 2.0 + 0 * k)
    _dam_run(runs / "dam_break_quick_wcsph_cfl=0.8.h5", 0.8, 0.01, 1.0 + 0 * k)
    (tmp_path / "ring_core.csv").write_text("delta_over_R,N,method,value,error,seconds\n"
                                            "0.2,32,midpoint,6e-2,6e-2,3e-6\n0.1,64,midpoint,1.5e-2,1.5e-2,6e-6\n")
    (tmp_path / "tree.csv").write_text("opening_angle,segments,points,relative_l2,seconds\n"
                                       "0,7000,12000,0,2.5e-2\n0.3,7000,12000,4e-4,6e-3\n0.5,7000,12000,3e-3,4e-3\n")
    from analysis.tests.synthetic_runs import write_scene_run
    for v in ("wcsph", "filament"):
        write_scene_run(runs / f"cylinder_static_quick_{v}.h5", v, frames=6)
    assert sa.main([str(tmp_path)]) == 0
    md = (tmp_path / "table.md").read_text()
    for label in ("spacing, all layers", "spacing, depth >= 0.1 m", "time step (cfl)", "core radius", "wake variant"):
        assert md.count(label) == 2, label
    assert md.count("Biot-Savart opening angle") == 3
    with open(tmp_path / "table.csv") as f:
        table = {(r["trade"], r["total_s"]): r for r in csv.DictReader(f)}
    # the spacing runs: 1.2 and 1.05 x the exact pressure, 20 steps of 1 and 0.5 ms
    assert table[("spacing, all layers", "0.02")]["error"] == "0.2"
    assert table[("spacing, all layers", "0.01")]["error"] == "0.05"
    assert table[("spacing, depth >= 0.1 m", "0.01")]["error"] == "0.05"
    assert table[("time step (cfl)", "0.02")]["error"] == "0.02"  # 0.01 m of L = 0.5 m
    import matplotlib.image as mpimg
    img = mpimg.imread(tmp_path / "cost_error.png")
    assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
    assert img[..., :3].std() > 0.01  # not blank


def test_variant_rows_cost_against_the_measured_near_wake(tmp_path):
    """The wake-variant trade: each run's median ms per step and |1 - score| of its near-wake v'
    against the measured values, the numbers analysis/wake_ranking.py computes."""
    from analysis import wake_ranking
    from analysis.tests.synthetic_runs import write_scene_run

    paths = [write_scene_run(tmp_path / f"cylinder_static_quick_{v}.h5", v, frames=6) for v in ("filament", "wcsph")]
    rows = sa.variant_rows(paths)
    assert [r.parameter for r in rows] == ["variant filament", "variant wcsph"]
    for r, p in zip(rows, paths):
        entry = wake_ranking.collect_entries({"x": p})["x"]
        assert r.error == pytest.approx(abs(1.0 - wake_ranking.score(entry["ratios"])), rel=1e-12)
        assert r.cost_ms == median_stage_ms(read_run(p))["total"] and r.cost_unit == "ms/step"
        assert r.trade == "wake variant" and r.steps == 120
        assert r.size == len(read_run(p).frame(0)["positions"])
    assert rows[0].cost_ms > rows[1].cost_ms  # the synthetic filament run has more stage columns


def _precision_params(params, precision):
    p = json.loads(json.dumps(params))
    p.setdefault("discretisation", {})["precision"] = precision
    return p


def test_precision_rows_tank_errors_drifts_and_front_against_the_double_run(tmp_path):
    params, ids, x, p = _tank()
    params = dict(params, tank={}, time={"output_interval": 0.5})
    frames = [(t, ids, x, p) for t in (0.0, 0.5, 1.0, 1.5, 2.0)]
    paths = {}
    for precision, scale in (("double", 1.0), ("float", 1.02)):
        path = _write_run(tmp_path / f"hydrostatic_quick_wcsph_precision={precision}.h5",
                          _precision_params(params, precision),
                          [(t, i, xx, scale * pp) for t, i, xx, pp in frames], np.full(20, 3.0), liquid=len(ids))
        # float: the last frame's densities 1 % low (volume +1/0.99 - 1) and every particle moving
        # at 0.01 sqrt(g H) along x (momentum drift 0.01); double: at rest, rho0 throughout. Both:
        # the frame at t = 0, inside the first 10 %, is ignored (densities 10 % off, moving).
        with h5py.File(path, "a") as f:
            first = f["frames"][sorted(f["frames"])[0]]
            first["density"][...] = 1.1 * RHO0
            first["velocities"][:, 2] = 1.0
            if precision == "float":
                last = f["frames"][sorted(f["frames"])[-1]]
                last["density"][...] = 0.99 * RHO0
                last["velocities"][:, 0] = 0.01 * np.sqrt(G * 0.5)
        paths[precision] = path
    dam = {}
    for precision, shift in (("float", 0.01), ("double", 0.0)):
        path = _dam_run(tmp_path / f"dam_break_quick_wcsph_precision={precision}.h5", 0.4, shift, np.full(20, 2.0))
        with h5py.File(path, "a") as f:
            doc = json.loads(f["parameters"].attrs["scene_json"])
            f["parameters"].attrs["scene_json"] = json.dumps(_precision_params(doc, precision))
        dam[precision] = path
    rows = sa.precision_rows([paths["float"], paths["double"]], [dam["float"], dam["double"]])
    by = {(r.trade, r.value): r for r in rows}
    assert by[("precision, tank pressure", 64.0)].error == pytest.approx(0.0, abs=1e-12)
    assert by[("precision, tank pressure", 32.0)].error == pytest.approx(0.02, rel=1e-9)
    assert by[("precision, tank volume drift", 64.0)].error == pytest.approx(0.0, abs=1e-12)
    assert by[("precision, tank volume drift", 32.0)].error == pytest.approx(1 / 0.99 - 1, rel=1e-9)
    assert by[("precision, tank momentum", 64.0)].error == pytest.approx(0.0, abs=1e-12)
    assert by[("precision, tank momentum", 32.0)].error == pytest.approx(0.01, rel=1e-9)
    ref, flt = by[("precision, dam-break front", 64.0)], by[("precision, dam-break front", 32.0)]
    assert ref.is_reference and ref.error == pytest.approx(0.0, abs=1e-12)
    assert flt.error == pytest.approx(0.02, rel=1e-9)  # 0.01 m of L = 0.5 m
    assert [r.value for r in rows[:3]] == [64.0] * 3  # the double run's rows first, whatever the file order
    # Without a double dam-break run there is nothing to compare the front against.
    assert not [r for r in sa.precision_rows([], [dam["float"]]) if "front" in r.trade]


def test_precision_front_without_common_times_is_left_out(tmp_path, capsys):
    dam = {}
    for precision, offset in (("double", 0.0), ("float", 10.0)):
        path = _dam_run(tmp_path / f"dam_break_quick_wcsph_precision={precision}.h5", 0.4, 0.0, np.full(20, 2.0))
        with h5py.File(path, "a") as f:
            doc = json.loads(f["parameters"].attrs["scene_json"])
            f["parameters"].attrs["scene_json"] = json.dumps(_precision_params(doc, precision))
            for name in f["frames"]:
                f["frames"][name].attrs["time"] += offset  # the float run's frames start after the double's end
        dam[precision] = path
    rows = sa.precision_rows([], [dam["double"], dam["float"]])
    assert [r.value for r in rows] == [64.0]
    assert "left out" in capsys.readouterr().err


def test_a_float_biot_savart_sum_stops_the_rings_convergence():
    """Why the Biot-Savart sums stay in double under discretisation.precision float
    (docs/method_choices.md "Precision"): the ring's axis velocity by Eq. 10 (R = Gamma = 1,
    delta = 1e-4, 129 axis points) against the thin ring's closed form. In double the midpoint
    rule converges at second order (measured 7.8e-6 at N = 1,024, 4.8e-7 at 4,096); summed in
    float, term after term as the C++ loop does, the round-off of N terms of one sign grows with N
    (1.6e-5, 4.1e-5; 1.6e-4 at 16,384) and stops the convergence near N = 1,000, where the paper
    bunny's wake holds 5,600 segments."""
    pts = sa.ring_axis_points()
    errors = {}
    for n in (1024, 4096):
        a = 2 * np.pi * np.arange(n) / n
        nodes = np.column_stack([np.cos(a), np.sin(a), np.zeros(n)])
        for dtype in (np.float64, np.float32):
            u = sa.midpoint_velocity_sequential(pts, nodes, 1.0, 1e-4, dtype)
            errors[n, dtype] = sa.axis_error_singular(u, pts)
    np.testing.assert_allclose(sa.midpoint_velocity_sequential(pts, nodes, 1.0, 1e-4),
                               sa.midpoint_velocity(pts, nodes, 1.0, 1e-4), rtol=1e-12)
    assert errors[1024, np.float64] / errors[4096, np.float64] > 12.0  # second order: 16
    assert errors[4096, np.float32] > errors[1024, np.float32]          # float: no convergence
    assert errors[4096, np.float32] > 20.0 * errors[4096, np.float64]
