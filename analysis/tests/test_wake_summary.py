"""The wake summary of a results folder: every variant's row is the second-half mean of the same
per-frame metrics computed directly (wake_metrics, surface_metrics), in the frame's own Cv."""
import csv

import matplotlib.image as mpimg
import numpy as np

from analysis import wake_summary as ws
from analysis.surface_metrics import frame_region, surface_stats
from analysis.tests.synthetic_runs import write_scene_run
from analysis.wake_metrics import vorticity, in_box
from analysis.wake_results import read_run

VARIANTS = ("wcsph", "vortex_particle", "filament", "filament_st")


def _results(tmp_path, frames=4):
    for v in VARIANTS:
        write_scene_run(tmp_path / f"cylinder_static_quick_{v}.h5", v, frames=frames)
    return tmp_path


def test_rows_equal_direct_metrics_of_the_late_frames(tmp_path):
    results = _results(tmp_path)
    out = tmp_path / "summary"
    md = ws.summarise(results, "cylinder_static_quick", out)
    assert all(v in md for v in VARIANTS)
    run = read_run(results / "cylinder_static_quick_filament.h5")
    p = run.parameters
    h, s, rho0 = p["discretisation"]["support_radius"], p["discretisation"]["spacing"], p["fluid"]["rest_density"]
    frames = [run.frame(k) for k in range(len(run.frame_names))]
    t_end = max(f["time"] for f in frames)
    late = [f for f in frames if f["time"] >= 0.5 * t_end]
    ens, curv = [], []
    for f in late:
        lo, hi = frame_region(f)
        vol = rho0 * s**3 / f["density"]
        w = np.linalg.norm(vorticity(f["positions"], f["velocities"], vol, h), axis=1)
        sel = in_box(f["positions"], lo, hi)
        ens.append(0.5 * np.sum(vol[sel] * w[sel] ** 2))
        curv.append(surface_stats(f, p, (lo, hi))["mean_abs_curvature"])
    row = next(r for r in (out.with_suffix(".csv")).read_text().splitlines() if r.startswith("filament,"))
    cells = row.split(",")
    assert int(cells[1]) == len(late)
    np.testing.assert_allclose(float(cells[2]), np.mean(ens), rtol=1e-12)
    np.testing.assert_allclose(float(cells[7]), np.mean(curv), rtol=1e-12)
    assert float(cells[5]) == 3.0  # filaments alive in the synthetic step table
    vp = next(r for r in (out.with_suffix(".csv")).read_text().splitlines() if r.startswith("vortex_particle,"))
    assert float(vp.split(",")[5]) == 40.0
    img = mpimg.imread(out.with_suffix(".png"))
    assert img.shape[0] > 400 and img.std() > 0.01


def test_ring_coherence_axis_follows_the_flow(tmp_path):
    rows = ws.run_series(write_scene_run(tmp_path / "r.h5", "filament", frames=2))
    assert len(rows) == 2
    assert all(0.0 <= r["ring_coherence"] <= 1.0 for r in rows)


def test_missing_runs_fail_with_a_clear_message(tmp_path):
    try:
        ws.summarise(tmp_path, "cylinder_static_quick", tmp_path / "x")
    except SystemExit as e:
        assert "no cylinder_static_quick_<variant>.h5" in str(e)
    else:
        raise AssertionError("expected SystemExit")


def test_near_wake_table_is_written_per_variant(tmp_path):
    """The summary also writes the near-wake probes (analysis/near_wake.py) for every variant;
    its v'_rms/U at x/D = 2 is the probe statistic computed directly."""
    from analysis import near_wake

    results = _results(tmp_path, frames=6)
    out = tmp_path / "summary"
    md = ws.summarise(results, "cylinder_static_quick", out)
    assert "Near wake" in md
    with open(tmp_path / "summary_near_wake.csv") as fh:
        table = list(csv.reader(fh))
    assert [r[0] for r in table[1:]] == list(VARIANTS)
    nw = near_wake.collect(results / "cylinder_static_quick_filament.h5")
    direct = near_wake.summary(nw)["v_rms_2"]
    row = next(r for r in table if r[0] == "filament")
    assert float(row[table[0].index("v'rms/U x/D=2 total v")]) == direct
    assert direct > 0.0  # the synthetic swirl moves v at x/D = 2
    img = mpimg.imread(tmp_path / "summary_near_wake.png")
    assert img.std() > 0.01


def test_long_runs_are_sampled_evenly_to_their_last_frame():
    assert ws.sampled_frames(6, 41) == list(range(6))
    picked = ws.sampled_frames(161, 41)
    assert len(picked) == 41 and picked[0] == 0 and picked[-1] == 160
    assert set(np.diff(picked)) == {4}
