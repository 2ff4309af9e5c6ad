// analyse() and realise() on the paper's three examples, at the seed pose and at a free pose.
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "contact/analyse.h"
#include "contact/realise.h"

namespace {

using catlas::bench::Loaded;
Loaded& example(int k) { return catlas::bench::scene(k); }

void BM_AnalyseAtSeed(benchmark::State& state) {
  Loaded& l = example(int(state.range(0)));
  for (auto _ : state) {
    catlas::clearAnalyseMemo();  // time analyse() itself, not its memo of the same pose
    benchmark::DoNotOptimize(catlas::analyse(*l.model, l.pose));
  }
}

void BM_AnalyseLifted(benchmark::State& state) {
  Loaded& l = example(int(state.range(0)));
  catlas::Pose p = l.pose;
  p.translation().z() += 0.3;
  for (auto _ : state) {
    catlas::clearAnalyseMemo();
    benchmark::DoNotOptimize(catlas::analyse(*l.model, p));
  }
}

void BM_RealiseSeed(benchmark::State& state) {
  Loaded& l = example(int(state.range(0)));
  catlas::RealiseOptions one;
  one.starts = 1;
  const catlas::Pose start = catlas::poseFromVector(*l.scene.seeds[0].pose);
  for (auto _ : state) {
    catlas::clearAnalyseMemo();
    benchmark::DoNotOptimize(catlas::realise(*l.model, l.seed, start, one));
  }
}

}  // namespace

BENCHMARK(BM_AnalyseAtSeed)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyseLifted)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RealiseSeed)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
