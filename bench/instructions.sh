#!/usr/bin/env bash
# Instructions per analyse() at each example's seed pose, counted by callgrind: exact and repeatable,
# where wall times on a shared two-core machine move by 50 % from run to run. Installs valgrind when
# it is missing, builds catlas_analyse_instructions in the given build directory.
#
# Usage: bench/instructions.sh [BUILD_DIR] [N]   (default: build, 3 analyses per scene)
# CATLAS_NO_BUILD=1 uses BUILD_DIR/bench/catlas_analyse_instructions as it is (an older commit's
# driver built by hand, for an A/B comparison; docs/PERFORMANCE.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
n="${2:-3}"
if ! command -v valgrind >/dev/null || [ ! -f /usr/include/valgrind/callgrind.h ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends valgrind
  cmake "$build" >/dev/null  # re-configure: the target exists only where the header does
fi
[ -n "${CATLAS_NO_BUILD:-}" ] || cmake --build "$build" --target catlas_analyse_instructions >/dev/null
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for scene in example1 example2 example3; do
  valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$out/$scene.cg" \
    "$build/bench/catlas_analyse_instructions" "$root/samples/$scene/scene.yaml" "$n" >"$out/$scene.txt" 2>"$out/$scene.err"
  total="$(grep -o 'Collected : [0-9]*' "$out/$scene.err" | grep -o '[0-9]*$')"
  printf '%s\t%s instructions per analyse()\t%s\n' "$scene" "$((total / n))" "$(head -1 "$out/$scene.txt")"
done
