#!/usr/bin/env bash
# Builds Release and runs the Google Benchmark targets, then times whole `catlas generate` runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CATLAS_BENCH_BUILD:-$root/build-bench}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCATLAS_BUILD_GUI=OFF -DCATLAS_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target catlas_bench catlas
"$build/bench/catlas_bench" --benchmark_min_time=0.5 "$@"
