"""The speed-accuracy trade: cost against error for the discretisation parameters, one table row
per run and a log-log cost-error plot with one line per trade.

    /usr/bin/python3 -m analysis.speed_accuracy results/speed_accuracy
    (the runs come from experiments/matrix/run_speed_accuracy.py, which calls this at the end)

Reads from FOLDER: runs/hydrostatic_quick_wcsph_spacing=*.h5, runs/dam_break_quick_wcsph_cfl=*.h5,
runs/{hydrostatic_quick,dam_break_quick}_wcsph_precision=*.h5, ring_convergence.csv
(build/validation/vortex_ring/ring_convergence), ring_core.csv and tree.csv
(written by run_speed_accuracy.py); writes FOLDER/table.md, table.csv, table.tex and cost_error.png. A trade
whose inputs are missing is left out (and named on stderr).

What each error is measured against (every one has an exact answer or a finest-run oracle):

1. Particle spacing s (h = 2 s), hydrostatic_quick, WCSPH. Exact answer p = rho0 g depth, as in
   validation/hydrostatic_tank/hydrostatic_tank_test.cpp: a particle's layer is its lattice layer in frame 0
   (by id), a layer's depth is (mass above + half its own) / (rho0 A) = (particles above + half
   its own) s^3 / A. Error = max over layers below the top two of |<p>_layer / (rho0 g depth) - 1|,
   the layer mean averaged over the frames in the second half of the run (the top two layers carry
   a few Pa, where clamping negative pressure makes the ratio meaningless). A second row per run
   ("depth >= 0.1 m") keeps only the layers at least 0.1 m deep (h of the coarsest run): the
   layers within h of the free surface miss part of their kernel support, an error that spans a
   fixed number of layers and so does not fall with s; it decides the first measure at s <= 1/30 m.
   Cost: median total ms
   per step (after 10 warm-up steps) and the summed total ms of every step (the simulation's
   wall time to the scene's end time, without output).
2. Time-step factor time.cfl, dam_break_quick, WCSPH. Oracle: the run with the smallest cfl.
   Front x_f(t) = largest liquid x in a frame; frames every 5 ms, both fronts interpolated
   linearly onto common times k * 5 ms inside both runs' frame ranges. Error = max over those times
   of |x_f - x_f,ref| / L, L = initial column length along x. Cost as in 1. The fraction of steps
   whose dt was set by the CFL bound (dt == dt_cfl) is reported: where the force bound or max_dt
   decides, cfl does not change the step.
3. Filament resolution N (segments per ring), ring validation program, R = Gamma = 1. Exact answers:
   "axis" = largest relative error of u_z at 129 axis points against the regularised closed form
   (delta/R = 0.1, no model error, only discretisation); "ring speed" = |U_N / U - 1| against
   U = Gamma/(4 pi R)(ln(8R/delta) - 1) at delta/R = 0.01 (that formula's own error, 1.8e-5 here, is
   the floor). Cost: ms per evaluation (129 axis points; or all N nodes for the speed), 1 thread,
   midpoint rule (the paper's Eq. 10) and exact straight segments as separate lines.
4. Core radius delta (wake.core_radius), same ring. Exact answer: the thin filament's (singular)
   axis velocity Gamma R^2 / (2 (R^2 + z^2)^1.5), delta -> 0, which is what the core regularises
   away; the error is the model error 1.5 (delta/R)^2 plus discretisation. N is what the runner's
   refinement gives for that delta (segments <= node_spacing = max(delta, 2 d0); here delta: N =
   the smallest power of two with 2 pi R / N <= delta), so cost grows as delta shrinks. Cost: ms
   per evaluation of the C++ Biot-Savart (the `wake` module), 1 thread.

6. (wake variants: see variant_rows.)
7. Precision of the pair loops (discretisation.precision double | float), WCSPH. hydrostatic_quick
   over 10 s: the hydrostatic error of 1 (exact answer), and two drifts over the run's frames
   (every 0.1 s) after its first 10 % (the start's settling: in the first step the densities jump
   from the hydrostatic start's to the summation's, 0.8 % in volume, the same in both
   precisions): volume, max_t |V(t)/V(t0) - 1| with V = sum_i m_i / rho_i and t0 the first of
   those frames (particle masses are constant, so this is the summation density's share of mass
   conservation), and momentum, max_t |sum_i m_i v_i| / (M sqrt(g H)) with M the liquid's mass
   and H the block's height (0 for the exact resting answer). dam_break_quick to 0.4 s, frames
   every 5 ms: the front x_f(t) of 2 against the double run. Cost as in 1; `value` is the bits
   of the pair loops' floats (64 or 32).

Trades 3 and 4 time the Biot-Savart sum the wake variants use, not whole wake-run steps; their
cost axis is ms per evaluation, drawn in its own panel.
5. Barnes-Hut opening angle theta (wake.opening_angle), a wake-like set of 120 tilted rings
   (about 4,000 segments, delta = 0.25 m) with 12,000 points in the same 15 x 5 x 2 m box. Oracle:
   the direct sum (theta = 0); error = relative L2 norm of the difference over all points. Cost:
   median ms per evaluation, 1 thread.
"""
from __future__ import annotations

import argparse
import csv
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from analysis.figures import plt, save_figure
from analysis.table_writer import write_tables
from analysis.wake_results import Run, median_stage_ms, read_run

# The bulk of the hydrostatic tank: layers at least this deep (h of the coarsest run, s = 0.05 m),
# the same liquid at every spacing. Shallower layers lie within the kernel support of the free
# surface, whose density deficit spans a fixed number of layers and so does not shrink with s.
BULK_DEPTH = 0.1

HEADERS = ("trade", "parameter", "value", "size", "steps", "cost_ms", "cost_unit", "total_s",
           "error", "error_against")


@dataclass
class Row:
    trade: str
    parameter: str
    value: float
    size: int            # liquid particles, or ring segments N
    steps: int           # time steps (0 for a ring evaluation)
    cost_ms: float       # median ms per step, or ms per Biot-Savart evaluation
    cost_unit: str
    total_s: float       # summed step time to the end time (NaN for a ring evaluation)
    error: float
    error_against: str
    is_reference: bool = False

    def cells(self):
        g = lambda v: "-" if isinstance(v, float) and math.isnan(v) else f"{v:.4g}"  # noqa: E731
        err = "0 (reference)" if self.is_reference else g(self.error)
        return (self.trade, self.parameter, g(self.value), str(self.size), str(self.steps) if self.steps else "-",
                g(self.cost_ms), self.cost_unit, g(self.total_s), err, self.error_against)


# --- 1. hydrostatic pressure -------------------------------------------------------------------

def hydrostatic_layers(z0, spacing: float, block_min_z: float, area: float):
    """Layer index of each particle (from its initial height) and the depth of each layer,
    (particles above + half its own) s^3 / A."""
    layer = np.rint((np.asarray(z0) - block_min_z) / spacing - 0.5).astype(int)
    count = np.bincount(layer).astype(float)
    above = np.concatenate([np.cumsum(count[::-1])[::-1][1:], [0.0]])
    depth = (above + 0.5 * count) * spacing**3 / area
    return layer, count, depth


def hydrostatic_error(layer, count, depth, pressures, rho0: float, g: float, skip_top: int = 2,
                      min_depth: float = 0.0) -> float:
    """max over layers below the top `skip_top` and at least `min_depth` deep of
    |<p>/(rho0 g depth) - 1|; `pressures` is a list of per-particle pressure arrays (one per frame,
    rows matching `layer`), averaged over frames."""
    ratio = np.zeros(len(count))
    for p in pressures:
        ratio += np.bincount(layer, weights=p, minlength=len(count)) / count / (rho0 * g * depth)
    ratio /= len(pressures)
    keep = (np.arange(len(count)) < len(count) - skip_top) & (depth >= min_depth)
    if not keep.any():
        raise ValueError("no layer below the top ones")
    return float(np.max(np.abs(ratio[keep] - 1.0)))


def hydrostatic_run_error(run: Run, min_depth: float = 0.0) -> float:
    p = run.parameters
    s = p["discretisation"]["spacing"]
    rho0 = p["fluid"]["rest_density"]
    g = -p["fluid"]["gravity"][2]
    block = p["liquid_blocks"][0]
    area = (block["max"][0] - block["min"][0]) * (block["max"][1] - block["min"][1])
    first = run.frame(0)
    layer_by_id = dict(zip(first["id"].tolist(), range(len(first["id"]))))
    layer, count, depth = hydrostatic_layers(first["positions"][:, 2], s, block["min"][2], area)
    t_end = float(run.frame(-1)["time"])
    pressures = []
    for k in range(len(run.frame_names)):
        f = run.frame(k)
        if float(f["time"]) < 0.5 * t_end:
            continue
        rows = np.array([layer_by_id[i] for i in f["id"].tolist()])
        p_frame = np.empty(len(first["id"]))
        p_frame[rows] = f["pressure"]
        pressures.append(p_frame)
    return hydrostatic_error(layer, count, depth, pressures, rho0, g, min_depth=min_depth)


# --- 2. dam-break front ------------------------------------------------------------------------

def front_history(run: Run):
    """(frame times, largest liquid x per frame)."""
    t, x = [], []
    for k in range(len(run.frame_names)):
        f = run.frame(k)
        t.append(float(f["time"]))
        x.append(float(np.max(f["positions"][:, 0])))
    return np.array(t), np.array(x)


def front_error(t, x, t_ref, x_ref, interval: float, length: float) -> float:
    """max over common times k*interval (inside both ranges) of |x - x_ref| / length, both
    fronts interpolated linearly."""
    lo, hi = max(t[0], t_ref[0]), min(t[-1], t_ref[-1])
    k = np.arange(math.ceil(lo / interval - 1e-9), math.floor(hi / interval + 1e-9) + 1)
    if len(k) < 2:
        raise ValueError("fewer than two common times")
    tc = k * interval
    return float(np.max(np.abs(np.interp(tc, t, x) - np.interp(tc, t_ref, x_ref))) / length)


def front_against(ref: Run):
    """A function of a run: front_error of its front against `ref`'s, at `ref`'s frame interval,
    relative to `ref`'s column length along x (raises ValueError without two common times)."""
    t_ref, x_ref = front_history(ref)
    block = ref.parameters["liquid_blocks"][0]
    length = block["max"][0] - block["min"][0]
    interval = ref.parameters["time"]["output_interval"]
    return lambda run: front_error(*front_history(run), t_ref, x_ref, interval, length)


def cfl_bound_fraction(run: Run) -> float:
    """Fraction of steps whose dt is the CFL bound."""
    s = run.steps
    return float(np.mean(np.isclose(s["dt"], s["dt_cfl"], rtol=1e-9, atol=0.0)))


# --- 3, 4. vortex ring -------------------------------------------------------------------------

def ring_axis_points(radius: float = 1.0):
    z = 2.0 * radius * np.arange(-64, 65) / 64.0
    return np.column_stack([np.zeros_like(z), np.zeros_like(z), z])


def singular_axis_velocity(gamma: float, radius: float, z):
    return gamma * radius**2 / (2.0 * (radius**2 + np.asarray(z) ** 2) ** 1.5)


def axis_error_singular(u, points, gamma: float = 1.0, radius: float = 1.0) -> float:
    """Largest |u - (0, 0, u_z exact)| / u_z exact over the axis points (singular closed form)."""
    exact = singular_axis_velocity(gamma, radius, points[:, 2])
    return float(np.max(np.linalg.norm(u - np.column_stack([0 * exact, 0 * exact, exact]), axis=1) / exact))


def midpoint_velocity(points, nodes, gamma: float, delta: float):
    """Eq. 10 in numpy: u = Gamma/(4 pi) sum t x r / (|r|^2 + delta^2)^1.5 over the segments of one
    closed polygon, r from each segment's midpoint to the point, t = the segment vector."""
    a, b = nodes, np.roll(nodes, -1, axis=0)
    t, m = b - a, 0.5 * (a + b)
    r = points[:, None, :] - m[None, :, :]
    w = (np.sum(r * r, axis=2) + delta**2) ** -1.5
    return gamma / (4 * np.pi) * np.einsum("pk,pkj->pj", w, np.cross(t[None, :, :], r))


def midpoint_velocity_sequential(points, nodes, gamma: float, delta: float, dtype=np.float64):
    """midpoint_velocity with every operation in `dtype` and each point's terms summed one after
    the other in segment order, as the C++ loop sums them: the arithmetic a float Biot-Savart
    sum would have (numpy's own sums are pairwise, which hides most of float's error)."""
    nodes, points = np.asarray(nodes, dtype), np.asarray(points, dtype)
    a, b = nodes, np.roll(nodes, -1, axis=0)
    t, m = b - a, dtype(0.5) * (a + b)
    r = points[:, None, :] - m[None, :, :]
    w = (np.sum(r * r, axis=2, dtype=dtype) + dtype(delta) ** 2) ** dtype(-1.5)
    total = np.add.accumulate(w[:, :, None] * np.cross(t[None, :, :], r), axis=1, dtype=dtype)[:, -1, :]
    return (dtype(gamma / (4 * np.pi)) * total).astype(np.float64)


def read_ring_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ring_rows(convergence_csv=None, core_csv=None) -> list[Row]:
    rows = []
    if convergence_csv is not None:
        for r in read_ring_csv(convergence_csv):
            delta = float(r["delta_over_R"])
            if r["case"] == "axis" and math.isclose(delta, 0.1):
                trade, against = f"resolution axis ({r['method']})", "regularised closed form, delta/R=0.1"
            elif r["case"] == "self_speed" and math.isclose(delta, 0.01):
                trade, against = f"resolution ring speed ({r['method']})", "Gamma/(4piR)(ln(8R/delta)-1), delta/R=0.01"
            else:
                continue
            n = int(r["N"])
            rows.append(Row(trade, "N segments", float(n), n, 0, 1e3 * float(r["seconds"]), "ms/evaluation",
                            float("nan"), abs(float(r["error"])), against))
    if core_csv is not None:
        for r in read_ring_csv(core_csv):
            n = int(r["N"])
            rows.append(Row(f"core radius ({r['method']})", "delta/R", float(r["delta_over_R"]), n, 0,
                            1e3 * float(r["seconds"]), "ms/evaluation", float("nan"), abs(float(r["error"])),
                            "singular axis velocity (thin filament)"))
    return rows


def tree_rows(tree_csv) -> list[Row]:
    """The opening-angle trade: ms per evaluation and relative L2 error against the direct sum
    (theta = 0, whose own row has error 0 and is the reference)."""
    rows = []
    for r in read_ring_csv(tree_csv):
        theta = float(r["opening_angle"])
        rows.append(Row("Biot-Savart opening angle", "theta", theta, int(r["points"]), 0, 1e3 * float(r["seconds"]),
                        "ms/evaluation", float("nan"), float(r["relative_l2"]),
                        f"direct sum, {r['segments']} segments (relative L2)", theta == 0.0))
    return rows


# --- assembling ---------------------------------------------------------------------------------

def _cost(run: Run):
    med = median_stage_ms(run, warmup=10)
    return med["total"], float(np.sum(run.steps["total_ms"])) / 1e3, len(run.steps["step"])


def _value(path: Path, key: str) -> float:
    m = re.search(rf"{key}=([0-9.eE+-]+?)(_|\.h5$)", path.name)
    if not m:
        raise ValueError(f"{path.name}: no {key}= in the name")
    return float(m.group(1))


def spacing_rows(paths) -> list[Row]:
    rows = []
    for p in sorted(paths, key=lambda q: -_value(q, "spacing")):
        run = read_run(p)
        if run.attrs.get("status") != "completed":
            print(f"speed_accuracy: {p.name} is {run.attrs.get('status')}, left out", file=sys.stderr)
            continue
        ms, total, steps = _cost(run)
        s = run.parameters["discretisation"]["spacing"]
        n = int(run.attrs["initial_liquid_count"])
        rows.append(Row("spacing, all layers", "spacing m", s, n, steps, ms, "ms/step", total,
                        hydrostatic_run_error(run), "p = rho0 g depth, layers below top two"))
        rows.append(Row(f"spacing, depth >= {BULK_DEPTH:g} m", "spacing m", s, n, steps, ms, "ms/step", total,
                        hydrostatic_run_error(run, BULK_DEPTH), f"p = rho0 g depth, layers >= {BULK_DEPTH:g} m deep"))
    return rows


def _completed(paths) -> list[Run]:
    """The runs of `paths` whose status is "completed", in order; the others are named on stderr."""
    runs = []
    for p in paths:
        run = read_run(p)
        if run.attrs.get("status") != "completed":
            print(f"speed_accuracy: {p.name} is {run.attrs.get('status')}, left out", file=sys.stderr)
            continue
        runs.append(run)
    return runs


def cfl_rows(paths):
    """Rows of the cfl trade and the CFL-bound fraction of each run (a dict by cfl)."""
    runs = _completed(paths)
    if len(runs) < 2:
        return [], {}
    runs.sort(key=lambda r: r.parameters["time"]["cfl"])
    ref = runs[0]
    against = front_against(ref)
    rows, fractions = [], {}
    for run in runs:
        cfl = run.parameters["time"]["cfl"]
        ms, total, steps = _cost(run)
        fractions[cfl] = cfl_bound_fraction(run)
        rows.append(Row("time step (cfl)", "time.cfl", cfl, int(run.attrs["initial_liquid_count"]), steps, ms,
                        "ms/step", total, against(run),
                        f"front x_f(t)/L vs cfl={ref.parameters['time']['cfl']:g} run", run is ref))
    return rows, fractions


# --- 7. precision -----------------------------------------------------------------------------

PRECISION_BITS = {"double": 64, "float": 32}


def _precision(run: Run) -> str:
    return run.parameters["discretisation"].get("precision", "double")


def tank_drifts(run: Run) -> tuple[float, float]:
    """(volume drift, momentum drift) of a resting-tank run over its frames after the first 10 % of
    its time, as defined in the module docstring (trade 7); masses from the scene (rho0 s^3 each,
    as the lattice blocks set)."""
    p = run.parameters
    rho0, s = p["fluid"]["rest_density"], p["discretisation"]["spacing"]
    g = -p["fluid"]["gravity"][2]
    block = p["liquid_blocks"][0]
    height = block["max"][2] - block["min"][2]
    if g * height <= 0.0:
        raise ValueError("tank_drifts needs gravity along -z and a liquid block of positive height")
    m = rho0 * s**3
    volume0, volume_drift, momentum_drift = None, 0.0, 0.0
    t_end = float(run.frame(-1)["time"])
    for k in range(len(run.frame_names)):
        f = run.frame(k)
        if float(f["time"]) < 0.1 * t_end:
            continue
        volume = float(np.sum(m / f["density"]))
        volume0 = volume if volume0 is None else volume0
        volume_drift = max(volume_drift, abs(volume / volume0 - 1.0))
        momentum = np.linalg.norm(np.sum(m * f["velocities"], axis=0))
        momentum_drift = max(momentum_drift, float(momentum / (m * len(f["id"]) * math.sqrt(g * height))))
    return volume_drift, momentum_drift


def precision_rows(tank_paths, dam_paths) -> list[Row]:
    """Rows of trade 7: per precision, the tank's hydrostatic error and drifts, and the dam-break
    front against the double run (which is the reference; without one, no front rows)."""
    rows = []
    by_bits = lambda r: -PRECISION_BITS[_precision(r)]  # noqa: E731  (double first)
    for run in sorted(_completed(tank_paths), key=by_bits):
        ms, total, steps = _cost(run)
        n, bits = int(run.attrs["initial_liquid_count"]), float(PRECISION_BITS[_precision(run)])
        volume, momentum = tank_drifts(run)
        for trade, error, against in (
                ("precision, tank pressure", hydrostatic_run_error(run), "p = rho0 g depth, layers below top two"),
                ("precision, tank volume drift", volume,
                 "max |V(t)/V(t0) - 1| after 10 % of the run, V = sum m/rho"),
                ("precision, tank momentum", momentum,
                 "max |sum m v| / (M sqrt(g H)) after 10 % of the run, exact 0")):
            rows.append(Row(trade, "pair-loop bits", bits, n, steps, ms, "ms/step", total, error, against))
    dams = sorted(_completed(dam_paths), key=by_bits)
    if dams and _precision(dams[0]) == "double":
        ref = dams[0]
        against = front_against(ref)
        for run in dams:
            ms, total, steps = _cost(run)
            try:
                error = against(run)
            except ValueError as e:  # frames that do not overlap the double run's
                print(f"speed_accuracy: precision front of {_precision(run)} left out: {e}", file=sys.stderr)
                continue
            rows.append(Row("precision, dam-break front", "pair-loop bits", float(PRECISION_BITS[_precision(run)]),
                            int(run.attrs["initial_liquid_count"]), steps, ms, "ms/step", total,
                            error, "front x_f(t)/L vs the double run", run is ref))
    return rows


# --- 6. wake variants ---------------------------------------------------------------------------

VARIANT_SCENE = "cylinder_static_quick"


def variant_rows(paths) -> list[Row]:
    """One row per completed run of VARIANT_SCENE: median ms per step against the distance of its
    near-wake lateral fluctuation from the measured one, |1 - score| with score the geometric mean
    of centreline v'_rms over the reference at x/D 1-3 (analysis/wake_ranking.py: Lourenco & Shih's
    PIV, figure-read). `value` is the variant's position in the list (the name is the parameter)."""
    from analysis.wake_ranking import collect_entries, score

    rows = []
    for k, p in enumerate(paths):
        run = read_run(p)
        if run.attrs.get("status") != "completed":
            print(f"speed_accuracy: {p.name} is {run.attrs.get('status')}, left out", file=sys.stderr)
            continue
        entries = collect_entries({run.variant: p})
        if run.variant not in entries:
            continue
        ms, total, steps = _cost(run)
        s = score(entries[run.variant]["ratios"])
        rows.append(Row("wake variant", f"variant {run.variant}", float(k), int(run.attrs["initial_liquid_count"]),
                        steps, ms, "ms/step", total, abs(1.0 - s),
                        "measured centreline v'_rms, x/D 1-3: 1 - geometric mean ratio, absolute"))
    return rows


def collect(folder: Path) -> tuple[list[Row], dict]:
    folder = Path(folder)
    runs = folder / "runs"
    rows = []
    sp = sorted(runs.glob("hydrostatic_quick_wcsph_spacing=*.h5"))
    rows += spacing_rows(sp) if sp else []
    cfl, fractions = cfl_rows(sorted(runs.glob("dam_break_quick_wcsph_cfl=*.h5")))
    rows += cfl
    conv, core = folder / "ring_convergence.csv", folder / "ring_core.csv"
    rows += ring_rows(conv if conv.exists() else None, core if core.exists() else None)
    tree = folder / "tree.csv"
    rows += tree_rows(tree) if tree.exists() else []
    variants = sorted(runs.glob(f"{VARIANT_SCENE}_*.h5"))
    rows += variant_rows(variants) if variants else []
    tank_precision = sorted(runs.glob("hydrostatic_quick_wcsph_precision=*.h5"))
    dam_precision = sorted(runs.glob("dam_break_quick_wcsph_precision=*.h5"))
    rows += precision_rows(tank_precision, dam_precision)
    order = list(dict.fromkeys(r.trade for r in rows))
    rows.sort(key=lambda r: order.index(r.trade))  # stable: each trade's rows together, in sweep order
    for name, present in (("spacing", sp), ("cfl", cfl), ("ring_convergence.csv", conv.exists()),
                          ("ring_core.csv", core.exists()), ("tree.csv", tree.exists()),
                          (f"{VARIANT_SCENE}_<variant>", variants),
                          ("precision", tank_precision or dam_precision)):
        if not present:
            print(f"speed_accuracy: no {name} inputs in {folder}, trade left out", file=sys.stderr)
    return rows, fractions


def write_table(rows: list[Row], prefix: Path) -> str:
    return write_tables(HEADERS, [r.cells() for r in rows], prefix)


def plot_cost_error(rows: list[Row], png: Path) -> None:
    """Error against cost, log-log, one line per trade (the oracle run itself is left out): SPH
    trades against the summed step time, Biot-Savart trades against ms per evaluation."""
    fig, axes = plt.subplots(1, 2, figsize=(13, 6.5))
    markers = "osD^v<>ph*"
    panels = ((axes[0], lambda r: r.cost_unit == "ms/step", lambda r: r.total_s,
               "simulation time to the end time, s (1 thread)"),
              (axes[1], lambda r: r.cost_unit == "ms/evaluation", lambda r: r.cost_ms,
               "ms per Biot-Savart evaluation (1 thread)"))
    for ax, pick, cost, xlabel in panels:
        trades = list(dict.fromkeys(r.trade for r in rows if pick(r)))
        for i, trade in enumerate(trades):
            pts = [r for r in rows if r.trade == trade and not r.is_reference and r.error > 0]
            if not pts:
                continue
            ax.loglog([cost(r) for r in pts], [r.error for r in pts], marker=markers[i % len(markers)],
                      label=f"{trade}: {pts[0].parameter}")
            for r in pts:
                if r.parameter.startswith("variant "):
                    label = r.parameter.split(" ", 1)[1]
                else:
                    label = f"{r.value:.0f}" if r.value == int(r.value) else f"{r.value:.3g}"
                ax.annotate(label, (cost(r), r.error), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("relative error")
        ax.grid(True, which="both", alpha=0.3)
        if trades:
            ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)
    axes[0].set_title("SPH: spacing h = 2s (hydrostatic), cfl (dam-break front), wake variants, precision")
    axes[1].set_title("Biot-Savart: ring segments N, core radius delta, tree opening angle")
    save_figure(fig, png)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder", type=Path)
    a = ap.parse_args(argv)
    rows, fractions = collect(a.folder)
    if not rows:
        print(f"speed_accuracy: nothing to tabulate in {a.folder}", file=sys.stderr)
        return 1
    print(write_table(rows, a.folder / "table"))
    for cfl, frac in sorted(fractions.items()):
        print(f"cfl={cfl:g}: dt set by the CFL bound in {100 * frac:.1f} % of the steps")
    plot_cost_error(rows, a.folder / "cost_error.png")
    print(f"wrote {a.folder / 'table.md'}, table.csv, table.tex, cost_error.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
