"""The shedding mode's street against the scene's Reynolds number: for each run of a sweep over
fluid.dynamic_viscosity (experiments/sweeps/reynolds_quick_cylinder.json), the nominal Re, whether
the street is on, the lines shed, the street's St beside the cylinder's St(Re) at that Re (the
relation the street follows: analysis/near_wake.experimental_strouhal gives the band of the
measurements), and what the liquid does with it: the street detector's verdict on the SPH part
v - u' (analysis/street_detector.py) with its St, and the centreline v'_rms/U at x/D = 2 of the
total, the overlay u' and the liquid part.

    /usr/bin/python3 -m experiments.matrix.sweep experiments/sweeps/reynolds_quick_cylinder.json \\
        --out results/reynolds_sweep
    /usr/bin/python3 -m analysis.reynolds_sweep results/reynolds_sweep [--out results/reynolds_sweep/table]
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

from analysis import near_wake, street_detector
from analysis.table_writer import write_tables
from analysis.wake_results import read_run

COLUMNS = ("nominal Re", "street", "lines shed", "street St", "experiment St", "liquid sheds",
           "liquid St", "v'/U total x/D 2", "v'/U overlay x/D 2", "v'/U liquid x/D 2")


def row(path: Path, skip: float) -> dict:
    run = read_run(path)
    wake = run.parameters.get("wake", {})
    nw = near_wake.collect(path, skip)
    d = street_detector.detect(nw, "liquid")
    at2 = {part: near_wake.centreline_v_rms(nw, part)[2.0] for part in near_wake.PARTS}
    band = near_wake.experimental_strouhal(nw.nominal_reynolds)
    shed = run.steps.get("elements_emitted")
    return {
        "nominal Re": f"{wake.get('nominal_reynolds', nw.nominal_reynolds):.0f}",
        "street": "on" if wake.get("street", False) else "off",
        "lines shed": int(shed.sum()) if shed is not None else 0,
        "street St": f"{wake['strouhal']:.3f}" if wake.get("street") else "-",
        "experiment St": f"{band[0]:.3f}-{band[1]:.3f}" if band else "none",
        "liquid sheds": "yes" if d["sheds"] else f"no ({d['reason']})",
        "liquid St": f"{d['strouhal']:.3f}" if math.isfinite(d["strouhal"]) else "-",
        **{f"v'/U {part} x/D 2": f"{at2[part]:.3f}" for part in near_wake.PARTS},
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder", type=Path)
    ap.add_argument("--skip", type=float, default=0.25, help="fraction of each run left out (default 0.25)")
    ap.add_argument("--out", type=Path, default=None,
                    help="write OUT.md/.csv/.tex (default: FOLDER/reynolds_sweep.*)")
    a = ap.parse_args(argv)
    runs = sorted(a.folder.glob("*.h5"))
    if not runs:
        raise SystemExit(f"reynolds_sweep: no runs in {a.folder}")
    rows = sorted((row(p, a.skip) for p in runs), key=lambda r: float(r["nominal Re"]))
    table = [[str(r[c]) for c in COLUMNS] for r in rows]
    print(write_tables(list(COLUMNS), table, a.out if a.out else a.folder / "reynolds_sweep"))


if __name__ == "__main__":
    main()
