#!/usr/bin/env bash
# Builds the scene-parser fuzzer with clang (libFuzzer, ASan, UBSan) in its own build folder and
# runs it for WAKE_FUZZ_SECONDS (default 30) seconds from the shipped scenes as seeds (CTest label
# "fuzz" of that build). Exit code non-zero on a crash; the input that crashed is kept in
# <build>/tests/fuzz/artifacts/. Without clang it prints a SKIPPED line and succeeds.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${WAKE_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${WAKE_FUZZ_SECONDS:-30}
jobs=${WAKE_JOBS:-$(nproc)}

cc=$(command -v clang || command -v clang-14 || true)
cxx=$(command -v clang++ || command -v clang++-14 || true)
if [[ -z "$cc" || -z "$cxx" ]]; then
  echo "fuzz_smoke: SKIPPED: clang not found (install clang and libclang-rt-14-dev)"
  exit 0
fi

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" -DWAKE_BUILD_FUZZERS=ON \
  -DWAKE_BUILD_TESTS=OFF -DWAKE_BUILD_BENCHMARKS=OFF -DWAKE_BUILD_PYTHON=OFF \
  -DWAKE_FUZZ_SECONDS="$seconds" >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" --target scene_parser_fuzzer -j "$jobs"
ctest --test-dir "$build" -L fuzz --output-on-failure
