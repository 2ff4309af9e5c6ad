#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset "fuzz": clang, ASan + UBSan) and runs each for SECONDS
# (default 60). Seed corpora come from samples/ and tests/ (made fresh each run, merged into the kept
# corpus under build-fuzz/corpus/); findings go to build-fuzz/findings/. Exit 1 when any target finds a
# crash, leak, timeout or out-of-memory: copy the input into tests/fuzz/regressions/<target>/ and fix it.
#   tests/fuzz/run.sh 10            # the short run installer/test.sh does
#   tests/fuzz/run.sh 1800          # the long run (30 min per target)
#   FUZZ_TARGETS="formula cf_text" tests/fuzz/run.sh 300
#   FUZZ_NO_BUILD=1 FUZZ_TARGETS=bundle tests/fuzz/run.sh 1800 &   # a second run beside a first one
set -euo pipefail
SECONDS_PER_TARGET="${1:-60}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="${CATLAS_FUZZ_BUILD:-$ROOT/build-fuzz}"
FUZZ_TARGETS="${FUZZ_TARGETS:-object_yaml scene_yaml formula cf_text graph_json bundle mesh}"
JOBS="$(nproc 2>/dev/null || echo 2)"

mkdir -p "$BUILD"
if [ -z "${FUZZ_NO_BUILD:-}" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCATLAS_FUZZ=ON \
    -DCATLAS_BUILD_TESTS=OFF -DCATLAS_BUILD_BENCH=OFF > "$BUILD/configure.log" 2>&1 \
    || { cat "$BUILD/configure.log"; exit 2; }
  # Only the fuzz targets (not the app or the GUI binary): the whole-tree ASan build is the slow part.
  built=()
  for t in $FUZZ_TARGETS; do [ -f "$ROOT/tests/fuzz/fuzz_$t.cpp" ] && built+=("fuzz_$t"); done
  case " $FUZZ_TARGETS " in *" bundle "*) built+=(make_bundle_seed) ;; esac
  cmake --build "$BUILD" -j "$JOBS" --target "${built[@]}"
fi

SEEDS="$(mktemp -d "$BUILD/seeds.XXXXXX")"  # one per run, so that runs side by side do not collide
trap 'rm -rf "$SEEDS"' EXIT
mkdir -p "$SEEDS"/{object_yaml,scene_yaml,formula,cf_text,graph_json,bundle,mesh} "$BUILD/findings" "$BUILD/corpus"

# Objects: every object file of samples/ and tests/fixtures/ (scenes are told apart by their "A:" key).
n=0
for f in "$ROOT"/samples/*/*.yaml "$ROOT"/tests/fixtures/*.yaml; do
  if grep -q '^A:' "$f"; then
    # Scenes: object paths made relative to samples/, the fuzzer's base folder.
    dir="$(basename "$(dirname "$f")")"
    sed -E "s#^(A|B): ([^{].*)#\\1: $dir/\\2#" "$f" > "$SEEDS/scene_yaml/$dir-$(basename "$f")"
  else
    cp "$f" "$SEEDS/object_yaml/$((n++))-$(basename "$f")"
  fi
done
# Formulas: the x/y/z formulas and ranges of the objects, one per file.
grep -hE '^\s*(- )?[xyz]: ' "$ROOT"/samples/*/*.yaml | sed -E 's/^\s*(- )?[xyz]: //' | sort -u |
  awk -v d="$SEEDS/formula" '{ print > (d "/f" NR) }'
# CFs: those of Example 1's generated graph.
grep -o '"cf": *"[^"]*"' "$ROOT/docs/results/example1.graph.json" | sed -E 's/"cf": *"(.*)"/\1/' | sort -u |
  awk -v d="$SEEDS/cf_text" '{ print > (d "/cf" NR) }'
# Graphs: the GUI test's sphere-on-slab graph (the fuzzer's objects).
cp "$ROOT/tests/ui/fixtures/sphere_on_slab.graph.json" "$SEEDS/graph_json/"
# Bundles: a real bundle of the sphere-on-slab sample with that graph.
if [ -x "$BUILD/tests/fuzz/make_bundle_seed" ]; then
  "$BUILD/tests/fuzz/make_bundle_seed" "$ROOT/samples/sphere_on_slab/scene.yaml" \
    "$ROOT/samples/sphere_on_slab/sphere.yaml" "$ROOT/samples/sphere_on_slab/slab.yaml" -- \
    "$SEEDS/bundle/sphere_on_slab.catlas" "$ROOT/tests/ui/fixtures/sphere_on_slab.graph.json"
fi
# Meshes: the mesh samples and fixtures, each behind the byte that selects its format (fuzz_mesh.cpp:
# 0 .stl, 1 .obj, 2 .ply, 3 .off, 4 .gltf).
for f in "$ROOT"/samples/*/*.{stl,obj,ply,off,gltf} "$ROOT"/tests/fixtures/*.{stl,obj,ply,off,gltf} \
         "$ROOT"/tests/fuzz/seeds/mesh/*; do
  [ -f "$f" ] || continue
  case "${f##*.}" in stl) b='\x00' ;; obj) b='\x01' ;; ply) b='\x02' ;; off) b='\x03' ;; gltf) b='\x04' ;; esac
  { printf "$b"; cat "$f"; } > "$SEEDS/mesh/$(basename "$f")"
done

dict_of() {
  case "$1" in
    object_yaml|scene_yaml) echo "-dict=$ROOT/tests/fuzz/dict/yaml.dict" ;;
    formula) echo "-dict=$ROOT/tests/fuzz/dict/formula.dict" ;;
    cf_text) echo "-dict=$ROOT/tests/fuzz/dict/cf.dict" ;;
    graph_json) echo "-dict=$ROOT/tests/fuzz/dict/json.dict" ;;
  esac
}

STATS="$BUILD/fuzz-stats.tsv"
[ -f "$STATS" ] || printf 'date\ttarget\tseconds\texecs\tcoverage\tcorpus\tresult\n' > "$STATS"
failed=0
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$ROOT/tests/fuzz/lsan.supp:print_suppressions=0"  # third-party leaks
for t in $FUZZ_TARGETS; do
  bin="$BUILD/tests/fuzz/fuzz_$t"
  if [ ! -x "$bin" ]; then echo "[fuzz] $t: not built, skipped"; continue; fi
  corpus="$BUILD/corpus/$t"
  mkdir -p "$corpus"
  log="$BUILD/findings/$t.log"
  echo "[fuzz] $t for ${SECONDS_PER_TARGET}s"
  rc=0
  started=$SECONDS
  # -timeout: one input may take at most 60 s (under ASan a valid object or bundle can take 20 s on a
  # loaded machine); -rss_limit_mb bounds memory.
  "$bin" "$corpus" "$SEEDS/$t" "$ROOT/tests/fuzz/regressions/$t" $(dict_of "$t") \
    -max_total_time="$SECONDS_PER_TARGET" -max_len=8192 -timeout=60 -rss_limit_mb=2048 \
    -artifact_prefix="$BUILD/findings/$t-" -print_final_stats=1 > "$log" 2>&1 || rc=$?
  ran=$((SECONDS - started))
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)"
  cov="$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo 0)"
  size="$(find "$corpus" -type f | wc -l)"
  result=ok
  if [ "$rc" -ne 0 ]; then result="FINDING(rc=$rc)"; failed=1; tail -40 "$log"; fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "$ran" "$execs" "$cov" "$size" "$result" >> "$STATS"
  echo "[fuzz] $t: $execs inputs, coverage $cov, corpus $size, $result"
done
exit "$failed"
