"""Near-wake validation of the wake variants on the quick static cylinder (issue 17, item 5).

Runs `wake-run` (path in WAKE_RUN) on experiments/scenes/cylinder_static_quick.json for 16 s
(its shedding mode, the scene's default) with every variant, one thread each, and measures the
near wake with analysis/near_wake.py, the same probes the main command reports:

- the filament variants' centreline v'_rms/U at x/D = 1, 1.5, 2 and 3 is at least 3x wcsph's
  (plain WCSPH: particle noise, no shedding at its resolved Re);
- their Strouhal number lies in the experimental band for a circular cylinder at the scene's
  nominal Re (near_wake.experimental_strouhal), widened by half a bin of the 11 s record's
  spectrum (0.03 in St): the spectrum cannot place the peak closer than that;
- vorticity confinement (issue 20), which users pick instead, makes the wake shed as well: its
  mean centreline v'_rms/U over x/D = 1.5, 2 and 3 is at least 3x wcsph's (2.5x at x/D = 1,
  where the confined eddies have not yet formed). Measured probe by probe 5.5-11x with the
  absolute pressure; with the scene's hydrostatic reference (2026-12-20) 5.7-12x, 2.9-12x and
  2.8-5.1x in three runs, means 8.4x, 6.8x and 3.9x: the shed wake is chaotic, so the bound is on
  the mean;
- the micropolar model (issue 20) at its defaults livens the wake further downstream, where its
  micro-rotation has had time to spin up: the mean centreline v'_rms/U over x/D = 3, 4, 5 and 7
  is at least 1.1x wcsph's. Measured 1.85x and 1.38x in two 2-thread runs whose code differed
  only in the rounding of one pair weight (absolute pressure), 1.42x, 1.18x and 1.15x in three
  runs with the scene's hydrostatic reference (2026-12-20): the shed wake is chaotic, so the
  bound is on the mean over the probes, not probe by probe (which ranged 0.9-2.2x), and below
  the runs' spread, which leaves it little margin;
- every variant completes the scene's time without a fault (exit code 0).
The vortex particle baseline is measured the same way and printed, not held to the 3x.
"""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from analysis import near_wake

ROOT = Path(__file__).resolve().parents[2]

SCENE = ROOT / "experiments" / "scenes" / "cylinder_static_quick.json"
VARIANTS = ("wcsph", "filament", "filament_st", "vortex_particle", "vorticity_confinement",
            "micropolar")
CLOSE_PROBES = (1.0, 1.5, 2.0, 3.0)


@pytest.fixture(scope="module")
def wakes(tmp_path_factory):
    wake_run = os.environ.get("WAKE_RUN")
    if not wake_run:
        pytest.fail("WAKE_RUN must name the wake-run program (CTest sets it)")
    out = tmp_path_factory.mktemp("near_wake")
    result = {}
    for v in VARIANTS:
        h5 = out / f"cylinder_static_quick_{v}.h5"
        run = subprocess.run([wake_run, str(SCENE), "--variant", v, "--time", "16", "--threads", "1",
                              "--out", str(h5), "--quiet"], capture_output=True, text=True)
        assert run.returncode == 0, f"{v}: exit {run.returncode}\n{run.stderr}"
        result[v] = near_wake.collect(h5)
    return result


def centreline(nw) -> dict:
    return {r["x_over_d"]: r["v_rms"] for r in near_wake.probe_stats(nw) if r["y_over_d"] == 0.0}


def test_filament_variants_shed_a_wake_three_times_livelier_than_wcsph(wakes):
    base = centreline(wakes["wcsph"])
    for v in VARIANTS:
        line = centreline(wakes[v])
        print(v, " ".join(f"x/D {x:g}: {line[x]:.3f} ({line[x] / base[x]:.1f}x)" for x in CLOSE_PROBES))
    for v in ("filament", "filament_st"):
        line = centreline(wakes[v])
        for x in CLOSE_PROBES:
            assert line[x] >= 3.0 * base[x], (v, x, line[x], base[x])


def test_vorticity_confinement_sheds_a_livelier_wake_than_wcsph(wakes):
    base, line = centreline(wakes["wcsph"]), centreline(wakes["vorticity_confinement"])
    probes = (1.5, 2.0, 3.0)
    ratio = sum(line[x] for x in probes) / sum(base[x] for x in probes)
    print(f"vorticity_confinement / wcsph, mean centreline v'_rms over x/D 1.5-3: {ratio:.2f}")
    assert ratio >= 3.0, ({x: line[x] for x in probes}, {x: base[x] for x in probes})


def test_micropolar_livens_the_wake_downstream(wakes):
    base, line = centreline(wakes["wcsph"]), centreline(wakes["micropolar"])
    far = (3.0, 4.0, 5.0, 7.0)
    ratio = sum(line[x] for x in far) / sum(base[x] for x in far)
    print(f"micropolar / wcsph, mean centreline v'_rms over x/D 3-7: {ratio:.2f}")
    assert ratio >= 1.1, ({x: line[x] for x in far}, {x: base[x] for x in far})


def test_filament_strouhal_number_in_the_experimental_band(wakes):
    for v in ("filament", "filament_st", "vortex_particle", "vorticity_confinement", "micropolar",
              "wcsph"):
        s = near_wake.summary(wakes[v])
        print(f"{v}: St {s['strouhal']:.3f} +- {s['strouhal_resolution']:.3f}, band "
              f"{s['strouhal_band']} at nominal Re {s['nominal_reynolds']:.0f}")
    for v in ("filament", "filament_st"):
        s = near_wake.summary(wakes[v])
        lo, hi = s["strouhal_band"]
        tol = s["strouhal_resolution"]
        assert lo - tol <= s["strouhal"] <= hi + tol, (v, s["strouhal"], lo, hi, tol)
