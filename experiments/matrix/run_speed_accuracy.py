"""Runs the speed-accuracy sweeps and writes results/speed_accuracy/{table.md,table.csv,cost_error.png}.

    /usr/bin/python3 -m experiments.matrix.run_speed_accuracy --out results/speed_accuracy

Six trades (analysis/speed_accuracy.py documents every error and its reference):
 1. spacing: hydrostatic_quick, wcsph, liquid spacing s in SPACINGS with h = 2 s (the coupled pair
    does not fit sweep.py's product grid, so the jobs are built here: the derived scene files are
    written to <out>/runs/scenes/), max_dt 10 ms (so dt = cfl h / c at every spacing), to the
    scene's end time (2 s).
 2. cfl: experiments/sweeps/speed_accuracy_cfl.json (dam_break_quick, time.cfl grid, frames every
    5 ms so the front can be compared at common times, max_dt raised from the scene's 1 ms to
    10 ms so that cfl = 0.8 sets the step), expanded by sweep.py, to 0.4 s.
 3. filament resolution: build/validation/vortex_ring/ring_convergence (N = 16 .. 4096 segments,
    midpoint and exact_segment, 1 thread) -> <out>/ring_convergence.csv.
 4. core radius: the C++ Biot-Savart (the `wake` Python module in <build>/python, 1 thread) on a
    ring of radius R = 1 with core delta, N = the smallest power of two with segments <= delta
    (the runner's refinement rule: node_spacing defaults to max(delta, 2 d0)), timed, on the 129
    axis points of the ring validation -> <out>/ring_core.csv.
 5. opening angle: the same module's Biot-Savart sum through the Barnes-Hut tree (wake.opening_angle)
    at theta in OPENING_ANGLES against the direct sum (theta = 0), 1 thread, on a wake-like set of
    filaments: 120 tilted rings (delta = 0.25 m, segments of 0.2 m, about 4,000) strewn through a
    15 x 5 x 2 m box with 12,000 points in it (the paper bunny's Cv after 2.5 s holds 5,600
    segments and 11,200 liquid particles) -> <out>/tree.csv.
 6. variants: cylinder_static_quick with every registered variant for 16 s (the near-wake
    validation's length), cost per step against the near wake's distance from the measured
    lateral fluctuation (analysis/wake_ranking.py).
 7. precision: experiments/sweeps/speed_accuracy_precision_tank.json (hydrostatic_quick for 10 s,
    frames every 0.1 s) and speed_accuracy_precision_dam_break.json (dam_break_quick to 0.4 s, frames
    every 5 ms), each with discretisation.precision double and float.
Every wake-run job runs with --threads 1, one at a time; completed runs are skipped on a re-run.
"""
from __future__ import annotations

import argparse
import copy
import json
import os
import subprocess
import sys
import time
from pathlib import Path

from experiments.matrix.executors import Job, execute
from experiments.matrix.run_matrix import ROOT, SCENES, default_wake_run, list_variants, matrix_jobs
from experiments.matrix.sweep import expand, load_definition
from experiments.wake_module import load_wake

SPACINGS = (0.05, 1.0 / 30.0, 0.025, 0.02)   # hydrostatic_quick's 0.6 x 0.6 x 0.5 block divides by each
CFL_SWEEP = ROOT / "experiments" / "sweeps" / "speed_accuracy_cfl.json"
PRECISION_SWEEPS = tuple(ROOT / "experiments" / "sweeps" / f"speed_accuracy_precision_{s}.json"
                         for s in ("tank", "dam_break"))
CORE_RADII = (0.4, 0.2, 0.1, 0.05, 0.025, 0.0125)   # delta / R
RING_MAX_SEGMENTS = 4096
OPENING_ANGLES = (0.0, 0.2, 0.3, 0.5, 0.7, 0.9)
VARIANT_TIME = 16.0  # s of cylinder_static_quick per variant, as validation/near_wake runs


def spacing_jobs(out: Path, threads: int = 1) -> list[Job]:
    base = json.loads((SCENES / "hydrostatic_quick.json").read_text())
    (out / "scenes").mkdir(parents=True, exist_ok=True)
    jobs = []
    for s in SPACINGS:
        doc = copy.deepcopy(base)
        doc["discretisation"]["spacing"] = s
        doc["discretisation"]["support_radius"] = 2.0 * s
        doc["time"]["max_dt"] = 0.01   # the scene's 1 ms cap would set dt at s = 0.05 instead of cfl h / c
        name = f"hydrostatic_quick_wcsph_spacing={s:.4g}"
        path = out / "scenes" / f"{name}.json"
        path.write_text(json.dumps(doc, indent=2) + "\n")
        jobs.append(Job(name, str(path), "wcsph", ("--threads", str(threads))))
    return jobs


def run_core_trade(build: Path, csv_path: Path, repeat_s: float = 0.05) -> None:
    """Axis velocity of a ring with core delta (N by the refinement rule) against the singular
    closed form Gamma R^2 / (2 (R^2 + z^2)^1.5), R = Gamma = 1, with seconds per evaluation."""
    import numpy as np
    from analysis.speed_accuracy import axis_error_singular, ring_axis_points
    wake = load_wake(build / "python")

    points = ring_axis_points()
    rows = ["delta_over_R,N,method,value,error,seconds"]
    for delta in CORE_RADII:
        n = 16
        while 2.0 * np.pi / n > delta:
            n *= 2
        a = 2.0 * np.pi * np.arange(n) / n
        nodes = np.column_stack([np.cos(a), np.sin(a), np.zeros(n)])
        for method in ("midpoint", "exact_segment"):
            calls, start = 0, time.perf_counter()
            while True:
                u = wake.induced_velocity(points, nodes, [(0, n, 1.0, delta)], method, 1)
                calls += 1
                if time.perf_counter() - start >= repeat_s:
                    break
            seconds = (time.perf_counter() - start) / calls
            err = axis_error_singular(u, points)
            rows.append(f"{delta:.6g},{n},{method},{err:.6e},{err:.6e},{seconds:.6e}")
    csv_path.write_text("\n".join(rows) + "\n")


def wake_like_filaments(seed: int = 1):
    """(nodes (K, 3), [(first, count, circulation, delta)], points (M, 3)) of the opening-angle trade."""
    import numpy as np
    rng = np.random.default_rng(seed)
    lo, hi = np.array([0.0, -2.5, 0.0]), np.array([15.0, 2.5, 2.0])
    nodes, filaments = [], []
    for f in range(120):
        radius, tilt = 0.3 + 0.5 * (f % 4), rng.uniform(0.0, np.pi)
        n = int(np.ceil(2 * np.pi * radius / 0.2))
        a = 2 * np.pi * np.arange(n) / n
        ring = np.column_stack([radius * np.cos(a) * np.cos(tilt), radius * np.sin(a),
                                radius * np.cos(a) * np.sin(tilt)])
        filaments.append((sum(len(x) for x in nodes), n, (-1.0 if f % 3 == 0 else 1.0) * (0.5 + 0.02 * f), 0.25))
        nodes.append(ring + rng.uniform(lo, hi) + rng.normal(0.0, 0.05, size=ring.shape))
    return np.vstack(nodes), filaments, rng.uniform(lo, hi, size=(12000, 3))


def run_tree_trade(build: Path, csv_path: Path, repeat_s: float = 0.3, threads: int = 1) -> None:
    """Median seconds per evaluation and relative L2 error against the direct sum, per theta."""
    import numpy as np
    wake = load_wake(build / "python")

    nodes, filaments, points = wake_like_filaments()
    direct = wake.induced_velocity(points, nodes, filaments, "midpoint", threads, 0.0)
    rows = ["opening_angle,segments,points,relative_l2,seconds"]
    for theta in OPENING_ANGLES:
        times, start = [], time.perf_counter()
        while not times or time.perf_counter() - start < repeat_s:
            t0 = time.perf_counter()
            u = wake.induced_velocity(points, nodes, filaments, "midpoint", threads, theta)
            times.append(time.perf_counter() - t0)
        err = float(np.linalg.norm(u - direct) / np.linalg.norm(direct))
        rows.append(f"{theta:g},{len(nodes)},{len(points)},{err:.6e},{float(np.median(times)):.6e}")
    csv_path.write_text("\n".join(rows) + "\n")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "speed_accuracy")
    ap.add_argument("--wake-run", type=Path, default=default_wake_run())
    ap.add_argument("--trades", default="spacing,cfl,resolution,core,tree,variants,precision",
                    help="comma-separated subset of spacing,cfl,resolution,core,tree,variants,precision")
    ap.add_argument("--analyse-only", action="store_true", help="only rebuild the table and plot")
    a = ap.parse_args(argv)
    trades = set(a.trades.split(","))
    build = Path(os.environ.get("WAKE_BUILD_DIR", ROOT / "build"))
    runs = a.out / "runs"
    runs.mkdir(parents=True, exist_ok=True)
    failed = []
    if not a.analyse_only:
        if "spacing" in trades:
            failed += execute(spacing_jobs(runs), runs, a.wake_run)
        if "cfl" in trades:
            d = load_definition(CFL_SWEEP)
            failed += execute(expand(d, runs, d["variants"]), runs, a.wake_run)
        if "precision" in trades:
            for sweep in PRECISION_SWEEPS:
                d = load_definition(sweep)
                failed += execute(expand(d, runs, d["variants"]), runs, a.wake_run)
        if "resolution" in trades:
            prog = build / "validation" / "vortex_ring" / "ring_convergence"
            csv = subprocess.run([str(prog), "--max-segments", str(RING_MAX_SEGMENTS), "--threads", "1"],
                                 check=True, capture_output=True, text=True).stdout
            (a.out / "ring_convergence.csv").write_text(csv)
        if "core" in trades:
            run_core_trade(build, a.out / "ring_core.csv")
        if "tree" in trades:
            run_tree_trade(build, a.out / "tree.csv")
        if "variants" in trades:
            jobs = matrix_jobs(["cylinder_static_quick"], list_variants(a.wake_run), 1, sim_time=VARIANT_TIME)
            failed += execute(jobs, runs, a.wake_run)
    from analysis.speed_accuracy import main as analyse
    rc = analyse([str(a.out)])
    return 1 if failed or rc else 0


if __name__ == "__main__":
    sys.exit(main())
