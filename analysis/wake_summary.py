"""The wake of every variant of one scene in numbers, computed the same way for each: per frame,
inside that frame's wake formation region Cv (the runner writes it for every variant),

- enstrophy (1/2 sum V |omega|^2) and mean |omega| of the liquid (corrected SPH vorticity,
  analysis/wake_metrics.py);
- ring coherence |sum omega . e_theta| / sum |omega| about the wake axis (through the centre of
  Cv's cross-section at the liquid's mid-depth, along v0), over r <= half Cv's width;
- wake elements alive (filaments or vortex particles, from the step table);
- free-surface particles in Cv and their mean and 95th-percentile |kappa| (analysis/surface_metrics.py);
- and, in OUT_near_wake.md/.csv/.tex/.png, the near-wake probes of analysis/near_wake.py: Reynolds
  and Strouhal numbers beside the experimental band, v'_rms/U and u'_rms/U on the centreline,
  the mean velocity deficit and the free surface's elevation rms and peak frequency;
- and, in OUT_ranking.md/.csv/.tex, every variant ranked on its near-wake v'_rms against the
  experimental values, its surface detail and its cost per step (analysis/wake_ranking.py).

The table averages the frames of the second half of each run (the first half is the wake
forming); the figure shows every frame.

    /usr/bin/python3 -m analysis.wake_summary RESULTS_DIR --scene cylinder_static_quick \\
        --out RESULTS_DIR/wake_summary_cylinder_static_quick

writes OUT.md, OUT.csv, OUT.tex and OUT.png. Runs are RESULTS_DIR/<scene>_<variant>.h5.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from analysis.figures import save_figure  # noqa: E402
from analysis.near_wake import near_wake_report  # noqa: E402
from analysis.wake_ranking import ranking_report  # noqa: E402
from analysis.surface_metrics import frame_region, surface_stats  # noqa: E402
from analysis.table_writer import write_tables  # noqa: E402
from analysis.wake_metrics import frame_metrics, in_box  # noqa: E402
from analysis.wake_results import flow_direction, read_run, scene_run_paths  # noqa: E402

VARIANT_ORDER = ("wcsph", "vortex_particle", "filament", "filament_st", "wcsph_st",
                 "vorticity_confinement", "micropolar",
                 # The filament variant with the paper's own sampling (wake.emission "sections"),
                 # run by the main command beside the scenes' default shedding mode.
                 "filament_sections")
METRICS = ("enstrophy", "mean_abs_vorticity", "ring_coherence", "elements_alive",
           "surface_count", "mean_abs_curvature", "p95_abs_curvature")
MAX_FRAMES = 41  # frames per run the metrics are computed on, evenly spaced
HEADERS = ("variant", "frames", "enstrophy m^3/s^2", "mean abs omega 1/s", "ring coherence",
           "elements alive", "surface particles", "mean abs kappa 1/m", "p95 abs kappa 1/m")


def sampled_frames(count: int, max_frames: int) -> list[int]:
    """Frame indices: all of them, or max_frames evenly spaced from the first to the last (the
    vorticity of a frame costs about a second on the quick scenes; a 16 s run has 161 frames)."""
    if count <= max_frames:
        return list(range(count))
    return sorted(set(np.round(np.linspace(0, count - 1, max_frames)).astype(int).tolist()))


def run_series(path, max_frames: int = MAX_FRAMES) -> list[dict]:
    """One row per sampled frame (sampled_frames) that has a wake region: the metrics of the
    module docstring."""
    run = read_run(path)
    p = run.parameters
    h = p["discretisation"]["support_radius"]
    s = p["discretisation"]["spacing"]
    rho0 = p["fluid"]["rest_density"]
    axis = flow_direction(p)
    steps = run.steps
    alive = steps.get("filaments_alive", 0 * steps["step"]) + steps.get("vortex_particles", 0 * steps["step"])
    rows = []
    for k in sampled_frames(len(run.frame_names), max_frames):
        fr = run.frame(k)
        region = frame_region(fr)
        if region is None:
            continue
        lo, hi = region
        x = np.asarray(fr["positions"], float)
        inside = in_box(x, lo, hi)
        if not inside.any():
            continue
        centre = 0.5 * (lo + hi)
        centre[2] = float(np.median(x[inside, 2]))
        width = 0.5 * float(np.max((hi - lo)[np.abs(axis) < 0.5]))
        row = frame_metrics(fr, h, rho0, rho0 * s**3, (lo, hi), centre, axis, (0.0, width))
        row.update(surface_stats(fr, p, region))
        at = np.searchsorted(steps["step"], fr.get("step", 0))
        row["elements_alive"] = float(alive[min(at, len(alive) - 1)]) if len(alive) else 0.0
        rows.append(row)
    return rows


def second_half_means(rows: list[dict]) -> dict:
    """Means of METRICS over the frames at t >= half the last frame's time (NaNs skipped)."""
    t_end = max(r["time"] for r in rows)
    late = [r for r in rows if r["time"] >= 0.5 * t_end]
    out = {"frames": len(late)}
    for m in METRICS:
        v = np.array([r[m] for r in late], float)
        out[m] = float(np.nanmean(v)) if np.isfinite(v).any() else float("nan")
    return out


def runs_of(results: Path, scene: str) -> dict:
    """{label: path}: VARIANT_ORDER first, then any other variant's runs of the scene."""
    return scene_run_paths(results, scene, VARIANT_ORDER)


def summarise(results, scene, out) -> str:
    results, out = Path(results), Path(out)
    runs = runs_of(results, scene)
    if not runs:
        raise SystemExit(f"wake_summary: no {scene}_<variant>.h5 in {results}")
    series = {v: run_series(p) for v, p in runs.items()}
    series = {v: r for v, r in series.items() if r}
    if not series:
        raise SystemExit(f"wake_summary: the {scene} runs have no frame with a wake region")
    table = []
    for v, rows in series.items():
        m = second_half_means(rows)
        table.append([v, m["frames"]] + [m[k] for k in METRICS])
    md = write_tables(HEADERS, table, out)

    fig, axes = plt.subplots(2, 4, figsize=(16, 7))
    for ax, m, label in zip(axes.flat, METRICS, HEADERS[2:]):
        for v, rows in series.items():
            ax.plot([r["time"] for r in rows], [r[m] for r in rows], label=v)
        ax.set_xlabel("t (s)")
        ax.set_title(label)
    axes.flat[0].legend(fontsize=8)
    axes.flat[-1].axis("off")
    fig.suptitle(f"wake metrics in Cv - {scene}")
    save_figure(fig, out.with_suffix(".png"))
    near = near_wake_report(runs, out.with_name(out.name + "_near_wake"))
    ranking = ranking_report(runs, out.with_name(out.name + "_ranking"))
    return (md + ("\nNear wake (analysis/near_wake.py):\n\n" + near if near else "")
            + ("\nRanking (analysis/wake_ranking.py):\n\n" + ranking if ranking else ""))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", type=Path)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--out", type=Path, required=True, help="prefix of the .md/.csv/.tex/.png files")
    a = ap.parse_args(argv)
    print(summarise(a.results, a.scene, a.out))


if __name__ == "__main__":
    main()
