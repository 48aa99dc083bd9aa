#!/usr/bin/python3
"""Convergence of the sampled vortex ring: a table and a plot of error against N and against cost.

Reads the CSV of ring_convergence (columns case, delta_over_R, N, method, value, error, seconds),
either from a file (--csv) or by running the program (--program). Prints one table per case with
the observed order, writes the plot to --png and, with --check, fails when the observed order
where it is expected to be 2 lies outside 2 +- --order-tolerance.

Observed orders:
  axis       the error is against an exact value: p_N = log2(e_{N/2} / e_N).
  self_speed the error against the ring-speed formula has a floor (the formula's own O(delta^2)
             term), so the order comes from successive differences of the computed speed:
             p_N = log2(|U_{N/2} - U_{N/4}| / |U_N - U_{N/2}|), which needs no exact value.
             It is expected to be 2 once the segment length 2 pi R / N is below delta.
"""

import argparse
import csv
import io
import math
import subprocess
import sys
from collections import defaultdict

# Segment length / delta at or below which second order is asserted with --check (for the
# coarsest of the three speeds a self_speed order uses).
SECOND_ORDER_LENGTH_OVER_CORE = 0.65


def read_rows(text):
    rows = []
    for r in csv.DictReader(io.StringIO(text)):
        rows.append({
            "case": r["case"],
            "delta_over_R": float(r["delta_over_R"]),
            "N": int(r["N"]),
            "method": r["method"],
            "value": float(r["value"]),
            "error": float(r["error"]),
            "seconds": float(r["seconds"]),
        })
    return rows


def group_series(rows):
    """{(case, delta_over_R, method): rows sorted by N}."""
    series = defaultdict(list)
    for r in rows:
        series[(r["case"], r["delta_over_R"], r["method"])].append(r)
    for key in series:
        series[key].sort(key=lambda r: r["N"])
    return dict(series)


def observed_orders(case, rows):
    """One order per row (None where it cannot be formed), see the module docstring."""
    orders = [None] * len(rows)
    for i in range(len(rows)):
        if case == "axis" and i >= 1:
            orders[i] = math.log2(abs(rows[i - 1]["error"]) / abs(rows[i]["error"]))
        elif case == "self_speed" and i >= 2:
            coarse = rows[i - 1]["value"] - rows[i - 2]["value"]
            fine = rows[i]["value"] - rows[i - 1]["value"]
            if fine != 0.0:
                orders[i] = math.log2(abs(coarse) / abs(fine))
    return orders


def length_over_core(n, delta_over_r):
    return 2.0 * math.pi / (n * delta_over_r)


def format_table(key, rows, orders):
    case, delta, method = key
    lines = [f"{case}, delta/R = {delta:g}, {method}",
             "| N | length/delta | error | observed order | seconds |",
             "|---:|---:|---:|---:|---:|"]
    for r, p in zip(rows, orders):
        order = f"{p:.3f}" if p is not None else "-"
        lines.append(f"| {r['N']} | {length_over_core(r['N'], delta):.3g} | {r['error']:+.3e} "
                     f"| {order} | {r['seconds']:.3e} |")
    return "\n".join(lines)


def check_orders(series, tolerance):
    """Messages for every order that should be 2 and is not."""
    failures = []
    for key, rows in series.items():
        case, delta, method = key
        for i, p in enumerate(observed_orders(case, rows)):
            if p is None:
                continue
            coarsest = rows[i - 1] if case == "axis" else rows[i - 2]
            if case == "self_speed" and (length_over_core(coarsest["N"], delta)
                                         > SECOND_ORDER_LENGTH_OVER_CORE):
                continue
            if abs(p - 2.0) > tolerance:
                failures.append(f"{case} delta/R={delta:g} {method} N={rows[i]['N']}: "
                                f"order {p:.3f}")
    return failures


def plot(series, png_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_n, ax_cost) = plt.subplots(1, 2, figsize=(12, 5))
    colours = {("axis", 0.1): "black", ("self_speed", 0.1): "tab:blue",
               ("self_speed", 0.03): "tab:orange", ("self_speed", 0.01): "tab:green"}
    styles = {"midpoint": ("-", "o"), "exact_segment": ("--", "s")}
    for (case, delta, method), rows in sorted(series.items()):
        colour = colours.get((case, delta), "grey")
        line, marker = styles.get(method, (":", "x"))
        label = f"{'axis' if case == 'axis' else 'ring speed'}, delta/R={delta:g}, {method}"
        n = [r["N"] for r in rows]
        err = [abs(r["error"]) for r in rows]
        cost = [r["seconds"] for r in rows]
        ax_n.loglog(n, err, line, marker=marker, color=colour, ms=4, label=label)
        ax_cost.loglog(cost, err, line, marker=marker, color=colour, ms=4, label=label)
    n_ref = [16, 8192]
    ax_n.loglog(n_ref, [5.0 * (16.0 / x) ** 2 for x in n_ref], ":", color="grey",
                label="slope -2")
    ax_n.set_xlabel("segments N")
    ax_n.set_ylabel("relative error")
    ax_n.set_title("Error against N (ring speed: against the ln(8R/delta) - 1 formula)")
    ax_cost.set_xlabel("seconds per evaluation (axis: 129 points; ring speed: all N nodes)")
    ax_cost.set_ylabel("relative error")
    ax_cost.set_title("Error against cost")
    for ax in (ax_n, ax_cost):
        ax.grid(True, which="both", alpha=0.3)
    ax_n.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--csv", help="CSV written by ring_convergence")
    source.add_argument("--program", help="path of ring_convergence, run to get the CSV")
    parser.add_argument("--max-segments", type=int, default=8192,
                        help="largest N, passed to --program")
    parser.add_argument("--png", required=True, help="output plot (PNG)")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 unless the expected orders are 2 +- --order-tolerance")
    parser.add_argument("--order-tolerance", type=float, default=0.1)
    args = parser.parse_args(argv)

    if args.csv:
        with open(args.csv, encoding="utf-8") as f:
            text = f.read()
    else:
        text = subprocess.run([args.program, "--max-segments", str(args.max_segments)],
                              check=True, capture_output=True, text=True).stdout
    series = group_series(read_rows(text))
    for key in sorted(series):
        rows = series[key]
        print(format_table(key, rows, observed_orders(key[0], rows)))
        print()
    plot(series, args.png)
    print(f"wrote {args.png}")

    if args.check:
        failures = check_orders(series, args.order_tolerance)
        for message in failures:
            print("order check failed:", message, file=sys.stderr)
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
