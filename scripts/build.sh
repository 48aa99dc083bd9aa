#!/usr/bin/env bash
# Configures and builds the harness (Release) into build/ with Debian's /usr/bin/python3.
# WAKE_BUILD_DIR, WAKE_BUILD_TYPE, WAKE_JOBS, WAKE_CMAKE_ARGS and WAKE_BUILD_TARGETS adjust it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${WAKE_BUILD_DIR:-$root/build}
jobs=${WAKE_JOBS:-$(nproc)}
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=${WAKE_BUILD_TYPE:-Release} \
  -DPython3_EXECUTABLE=/usr/bin/python3 ${WAKE_CMAKE_ARGS:-} >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log"; exit 1; }
# WAKE_BUILD_TARGETS: only these targets (space-separated), e.g. the main job's runner; default all.
targets=()
for t in ${WAKE_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
