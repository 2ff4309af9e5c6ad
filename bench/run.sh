#!/usr/bin/env bash
# Builds Release and runs the Google Benchmark targets, then times whole `catlas generate` runs.
#
# Usage: bench/run.sh [--runs N] [--threads T] [--scenes "example1 example2 ..."] [--no-micro] [BENCHMARK ARGS...]
#   --runs N      whole-process runs per scene (default 5); the median wall time is reported
#   --threads T   passed to catlas generate (default 2: both cores of the reference machine)
#   --scenes S    scene directories under samples/ (default: example1 example2 example3)
#   --no-micro    skip the Google Benchmark part
# CATLAS_BENCH_WHOLE=1 also runs the whole-graph benchmarks (BM_Generate/K/0; minutes each).
# The whole-process part prints one line per scene: median, min and max wall seconds, peak RSS (MiB,
# the largest of the runs), states and analyse() calls of the last run, and writes the raw times to
# $build/bench-times.tsv. Not part of ctest; docs/PERFORMANCE.md records what it printed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CATLAS_BENCH_BUILD:-$root/build-bench}"
runs=5 threads=2 micro=1
scenes=(example1 example2 example3)
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --scenes) read -r -a scenes <<< "$2"; shift 2 ;;
    --no-micro) micro=0; shift ;;
    *) args+=("$1"); shift ;;
  esac
done
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCATLAS_BUILD_GUI=OFF -DCATLAS_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target catlas_bench catlas
if [ $micro = 1 ]; then
  filter='-BM_Generate/[0-9]+/0'
  [ "${CATLAS_BENCH_WHOLE:-0}" = 1 ] && filter='.'
  "$build/bench/catlas_bench" --benchmark_min_time=0.5 --benchmark_filter="$filter" "${args[@]+"${args[@]}"}"
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
times="$build/bench-times.tsv"
printf "scene\trun\twall_s\tpeak_rss_MiB\n" > "$times"
printf "\nwhole process: catlas generate SCENE --threads %s, %s runs each (median of wall time)\n" "$threads" "$runs"
printf "%-14s %9s %9s %9s %10s %7s %14s\n" scene median_s min_s max_s rss_MiB states analyse_calls
for scene in "${scenes[@]}"; do
  walls=()
  peak=0
  for ((i = 1; i <= runs; ++i)); do
    /usr/bin/time -f "%e %M" -o "$work/time" "$build/app/catlas" generate "$root/samples/$scene/scene.yaml" \
      --threads "$threads" > "$work/summary"
    read -r wall rss < "$work/time"
    walls+=("$wall")
    rss=$((rss / 1024))
    [ "$rss" -gt "$peak" ] && peak=$rss
    printf "%s\t%d\t%s\t%d\n" "$scene" "$i" "$wall" "$rss" >> "$times"
  done
  sorted=($(printf "%s\n" "${walls[@]}" | sort -g))
  n=${#sorted[@]}
  if ((n % 2)); then median=${sorted[n / 2]}; else median=$(awk -v a="${sorted[n / 2 - 1]}" -v b="${sorted[n / 2]}" 'BEGIN { print (a + b) / 2 }'); fi
  states=$(sed -nE 's/^states ([0-9]+),.*/\1/p' "$work/summary")
  calls=$(sed -nE 's/.*analyse calls ([0-9]+),.*/\1/p' "$work/summary")
  printf "%-14s %9s %9s %9s %10d %7s %14s\n" "$scene" "$median" "${sorted[0]}" "${sorted[n - 1]}" "$peak" "$states" "$calls"
done
