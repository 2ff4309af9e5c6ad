#!/usr/bin/env bash
# Scaling study (issue 6, item 4): generation time and hypothesis counts against N_A * N_B.
# The family: A is the sphere of samples/sphere_on_slab (one face, N_A = 1); B is a regular k-gon
# prism (circumradius 3, height 1, top face at z = 0), built as a mesh and turned into an object by
# `catlas import-mesh`, so it has k + 2 planar faces, 3k straight edges and 2k vertices
# (N_B = 6k + 2 elements). The seed is the sphere (radius 1) resting on the top face's centre.
#
# Usage: bench/scaling.sh [K...]     (default K = 3 4 5 6 8 10)
#        bench/scaling.sh --plot-only (redraws docs/scaling.png from docs/results/scaling.tsv)
# Writes docs/results/scaling.tsv and docs/scaling.png (gnuplot; installed with apt-get when missing).
# Each case runs `catlas generate --threads 2` once under /usr/bin/time (wall seconds, peak RSS).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CATLAS_BUILD:-$root/build}"
catlas="$build/app/catlas"
[ -x "$catlas" ] || { echo "scaling.sh: build first (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
if ! command -v gnuplot >/dev/null; then
  if [ "$(id -u)" = 0 ]; then apt-get install -y gnuplot-nox >/dev/null; else echo "scaling.sh: needs gnuplot (apt-get install gnuplot-nox)" >&2; exit 2; fi
fi
out="$root/docs/results/scaling.tsv"
plot_only=0
[ "${1:-}" = "--plot-only" ] && plot_only=1 && shift
ks=("$@")
[ ${#ks[@]} -gt 0 ] || ks=(3 4 5 6 8 10)
[ $plot_only = 1 ] && ks=()
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
[ $plot_only = 1 ] || printf "k\tN_A\tN_B\tN_A*N_B\tstates\thypothesized\tanalyse_calls\twall_s\tpeak_rss_MB\n" > "$out"

prism_obj() {  # k, file: a closed k-gon prism as triangles, outward-facing
  awk -v k="$1" 'BEGIN {
    pi = atan2(0, -1); R = 3
    for (i = 0; i < k; ++i) printf "v %.12f %.12f 0\n", R * cos(2 * pi * i / k), R * sin(2 * pi * i / k)
    for (i = 0; i < k; ++i) printf "v %.12f %.12f -1\n", R * cos(2 * pi * i / k), R * sin(2 * pi * i / k)
    for (i = 1; i < k - 1; ++i) printf "f 1 %d %d\n", i + 1, i + 2                      # top, normal +z
    for (i = 1; i < k - 1; ++i) printf "f %d %d %d\n", k + 1, k + i + 2, k + i + 1      # bottom, normal -z
    for (i = 0; i < k; ++i) {
      a = i + 1; b = (i + 1) % k + 1
      printf "f %d %d %d\nf %d %d %d\n", a, k + a, k + b, a, k + b, b                   # side quad
    }
  }' > "$2"
}

for k in "${ks[@]+"${ks[@]}"}"; do
  dir="$work/k$k"
  mkdir -p "$dir"
  prism_obj "$k" "$dir/prism.obj"
  "$catlas" import-mesh "$dir/prism.obj" --out "$dir/prism.yaml" --role B >/dev/null
  cp "$root/samples/sphere_on_slab/sphere.yaml" "$dir/sphere.yaml"
  printf "name: sphere on a %d-gon prism\nA: sphere.yaml\nB: prism.yaml\n" "$k" > "$dir/scene.yaml"
  # The seed: the sphere (radius 1) on the top face's centre; its CF as analyse() names it.
  cf="$("$catlas" classify "$dir/scene.yaml" --pose "0 0 1 0 0 0" --json | grep -o '"cf": *"[^"]*"' | sed -E 's/.*: *"(.*)"/\1/')"
  na=$("$catlas" inspect "$dir/sphere.yaml" --json | grep -oE '"name": *"[fev][AB][0-9]+"' | wc -l)
  nb=$("$catlas" inspect "$dir/prism.yaml" --json | grep -oE '"name": *"[fev][AB][0-9]+"' | wc -l)
  /usr/bin/time -f "%e %M" -o "$dir/time" "$catlas" generate "$dir/scene.yaml" --seed "$cf" --threads 2 \
    --out "$dir/graph.json" > "$dir/summary"
  read -r wall rss < "$dir/time"
  graphStat() { grep -o "\"$1\": *[0-9.]*" "$dir/graph.json" | head -1 | sed -E 's/.*: *//'; }
  states=$(sed -nE 's/^states ([0-9]+),.*/\1/p' "$dir/summary")
  printf "%d\t%d\t%d\t%d\t%d\t%s\t%s\t%s\t%.1f\n" "$k" "$na" "$nb" $((na * nb)) "$states" "$(graphStat hypothesized)" \
    "$(graphStat analyse_calls)" "$wall" "$(awk -v r="$rss" 'BEGIN { print r / 1024 }')" >> "$out"
  tail -1 "$out"
done

gnuplot <<EOF
set terminal pngcairo size 900,600 font "sans,11"
set output "$root/docs/scaling.png"
set title "Generation against N_A N_B: a sphere around regular k-gon prisms (bench/scaling.sh)"
set xlabel "N_A N_B (surface elements of A times those of B)"
set ylabel "wall seconds / hypotheses"
set logscale xy
set key bottom right
set grid
set fit quiet
set fit logfile "/dev/null"
f(x) = a * x
a = 1
fit f(x) "$out" using 4:8 via a
# Sec. 6: at most 9x + C(3x,2) + C(3x,3) CFs of up to three PCs can be hypothesized, x = N_A N_B.
bound(x) = 9 * x + 3 * x * (3 * x - 1) / 2 + 3 * x * (3 * x - 1) * (3 * x - 2) / 6
plot "$out" using 4:8 with linespoints lw 2 pt 7 title "wall seconds (2 threads)", \
     "$out" using 4:6 with linespoints lw 2 pt 5 title "hypothesized CFs", \
     "$out" using 4:5 with linespoints lw 2 pt 9 title "valid states", \
     f(x) with lines dt 2 title sprintf("linear fit to time: %.3g s per element pair", a), \
     bound(x) with lines dt 3 title "Sec. 6 bound on hypotheses, O(N_A^3 N_B^3)"
EOF
echo "wrote $out and $root/docs/scaling.png"
