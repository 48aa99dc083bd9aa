#!/usr/bin/env bash
# The default experiment, small enough for a laptop: the quick dam break with every registered
# variant on 2 threads, then its timing table (Markdown, CSV, LaTeX) and figures, in results/default/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${WAKE_BUILD_DIR:-$root/build}
out=${WAKE_RESULTS_DIR:-$root/results/default}
threads=${WAKE_THREADS:-2}
bash "$root/scripts/setup.sh"
WAKE_BUILD_DIR="$build" bash "$root/scripts/build.sh"

mkdir -p "$out"
runs=()
for variant in $("$build/experiments/runner/wake-run" --list-variants); do
  h5="$out/dam_break_quick_${variant}.h5"
  "$build/experiments/runner/wake-run" "$root/experiments/scenes/dam_break_quick.json" \
    --variant "$variant" --threads "$threads" --out "$h5"
  runs+=("$h5")
done
/usr/bin/python3 "$root/analysis/stage_table.py" "${runs[@]}" --out "$out/table"
/usr/bin/python3 "$root/analysis/plot_step_times.py" "${runs[@]}" --png "$out/step_times.png"
for h5 in "${runs[@]}"; do
  /usr/bin/python3 "$root/analysis/plot_frame.py" "$h5" --frame -1 --png "${h5%.h5}_last_frame.png"
done
echo "run_default: results in $out (table.md/.csv/.tex, step_times.png, *_last_frame.png, *.h5 + *.xmf)"
