"""Near-wake validation of the wake variants on the quick static cylinder.

Runs `wake-run` (path in WAKE_RUN) on experiments/scenes/cylinder_static_quick.json for 24 s
(its shedding mode, the scene's default; 5.7 periods of its St 0.21 after the first quarter)
with every variant, and the filament variant once more below the onset of shedding (viscosity
x40: nominal Re 37.5), one thread each, and measures the near wake with analysis/near_wake.py,
the probes the main command reports. Nothing a variant prescribes is scored as its result: the
filament variants set the street's frequency and its overlay u', so their scores use the
liquid's own SPH part v - u' (`liquid`), and the street detector (analysis/street_detector.py)
decides whether a run sheds before any Strouhal number is read:

- plain WCSPH sheds no street at this resolution (resolved Re 37): the detector rejects it, so
  its spectral peak is no St; the filament variant below the onset is rejected too;
- the filament variants' liquid part sheds, and at the street's frequency (the coupling: the
  liquid follows the synthesised street; the frequency itself is the scene's St(Re), so this is
  a check of the mechanism, not a score), and its mean centreline v'_rms/U over x/D = 1, 1.5, 2
  and 3 is at least 1.5x wcsph's (most of the total v' is the overlay u' itself: the liquid's
  own part is 2-3x wcsph's near the body and 1.5x at x/D 3);
- vorticity confinement, which users pick instead, makes the wake livelier: its mean centreline
  v'_rms/U over x/D = 1.5, 2 and 3 is at least 3x wcsph's (the shed wake is chaotic, so the bound
  is on the mean); where the detector finds a street in it, its St (emergent: nothing sets it)
  is printed beside the experimental band;
- the micropolar model at its defaults livens the wake further downstream: the mean centreline
  v'_rms/U over x/D = 3, 4, 5 and 7 is at least 1.1x wcsph's;
- every run completes the scene's time without a fault (exit code 0).
The vortex particle baseline is measured the same way and printed, not held to a bound.
"""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import h5py
import pytest

from analysis import near_wake, street_detector

ROOT = Path(__file__).resolve().parents[2]

SCENE = ROOT / "experiments" / "scenes" / "cylinder_static_quick.json"
VARIANTS = ("wcsph", "filament", "filament_st", "vortex_particle", "vorticity_confinement",
            "micropolar")
CLOSE_PROBES = (1.0, 1.5, 2.0, 3.0)


SECONDS, SKIP = "24", 0.25
# Viscosity x40: nominal Re 1000 x 1.5 x 1 / 40 = 37.5, below the onset of shedding (47).
STEADY = ("filament_steady", "filament", ["--set", "fluid.dynamic_viscosity=40"])


@pytest.fixture(scope="module")
def wakes(tmp_path_factory):
    wake_run = os.environ.get("WAKE_RUN")
    if not wake_run:
        pytest.fail("WAKE_RUN must name the wake-run program (CTest sets it)")
    out = tmp_path_factory.mktemp("near_wake")
    result = {}
    for name, variant, extra in [(v, v, []) for v in VARIANTS] + [STEADY]:
        h5 = out / f"cylinder_static_quick_{name}.h5"
        run = subprocess.run([wake_run, str(SCENE), "--variant", variant, "--time", SECONDS,
                              "--threads", "1", "--out", str(h5), "--quiet", *extra],
                             capture_output=True, text=True)
        assert run.returncode == 0, f"{name}: exit {run.returncode}\n{run.stderr}"
        result[name] = near_wake.collect(h5, SKIP)
        result[name].street_strouhal = json.loads(
            h5py.File(h5, "r")["parameters"].attrs["scene_json"])["wake"].get("strouhal")
    return result


def centreline(nw, part="total") -> dict:
    return near_wake.centreline_v_rms(nw, part)


def verdict(name, d) -> str:
    return (f"{name} [{d['part']}]: v'_rms/U {d['v_rms']:.3f}, peak {d['peak_hz']:.3f} Hz with "
            f"{d['peak_share']:.2f} of the power, {d['periods']:.1f} periods: "
            + (f"sheds, St {d['strouhal']:.3f}" if d["sheds"] else f"no street ({d['reason']})"))


def test_the_detector_rejects_plain_wcsph_and_the_steady_filament_run(wakes):
    for name in ("wcsph", "filament_steady"):
        for part in ("total", "liquid"):
            d = street_detector.detect(wakes[name], part)
            print(verdict(name, d))
            assert not d["sheds"], (name, part, d)


def test_filament_liquid_follows_the_street(wakes):
    base = centreline(wakes["wcsph"])
    for v in ("filament", "filament_st"):
        d = street_detector.detect(wakes[v], "liquid")
        print(verdict(v, d), f"(street St {wakes[v].street_strouhal:.3f})")
        assert d["sheds"], (v, d)
        # The peak of a 18 s record is placed to within half a bin, 0.5 / 18 s in f.
        resolution = 0.5 * wakes[v].body.width / (wakes[v].body.speed * 18.0)
        assert abs(d["strouhal"] - wakes[v].street_strouhal) <= resolution, (v, d)
        line = centreline(wakes[v], "liquid")
        print(v, "liquid part", " ".join(f"x/D {x:g}: {line[x]:.3f} ({line[x] / base[x]:.1f}x)"
                                         for x in CLOSE_PROBES))
        ratio = sum(line[x] for x in CLOSE_PROBES) / sum(base[x] for x in CLOSE_PROBES)
        assert ratio >= 1.5, (v, ratio, line, base)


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


def test_emergent_streets_are_printed_beside_the_experimental_band(wakes):
    for v in ("vortex_particle", "vorticity_confinement", "micropolar"):
        d = street_detector.detect(wakes[v], "total")
        band = near_wake.experimental_strouhal(wakes[v].nominal_reynolds)
        print(verdict(v, d), f"(experiment at nominal Re {wakes[v].nominal_reynolds:.0f}: {band})")
