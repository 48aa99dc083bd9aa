#!/usr/bin/env bash
# Configures and builds the harness (Release) into build/ with Debian's /usr/bin/python3.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${WAKE_BUILD_DIR:-$root/build}
jobs=${WAKE_JOBS:-$(nproc)}
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=${WAKE_BUILD_TYPE:-Release} \
  -DPython3_EXECUTABLE=/usr/bin/python3 ${WAKE_CMAKE_ARGS:-} >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs"
