// analyse() and realise() on the paper's three examples, at the seed pose and at a free pose.
#include <benchmark/benchmark.h>

#include "contact/analyse.h"
#include "contact/realise.h"
#include "io/scene_file.h"

namespace {

struct Loaded {
  catlas::Scene scene;
  std::unique_ptr<catlas::ContactModel> model;
  catlas::ContactFormation seed;
  catlas::Pose pose;
};

Loaded& example(int k) {
  static std::map<int, Loaded> cache;
  auto it = cache.find(k);
  if (it != cache.end()) return it->second;
  Loaded& l = cache[k];
  l.scene = catlas::loadSceneFile(std::string(CATLAS_SAMPLES_DIR) + "/example" + std::to_string(k) + "/scene.yaml");
  l.model = std::make_unique<catlas::ContactModel>(l.scene.a, l.scene.b, l.scene.tolerance);
  l.seed = catlas::parseContactFormation(l.scene.seeds[0].cf, l.scene.a, l.scene.b);
  l.pose = catlas::realise(*l.model, l.seed, catlas::poseFromVector(*l.scene.seeds[0].pose)).pose;
  return l;
}

void BM_AnalyseAtSeed(benchmark::State& state) {
  Loaded& l = example(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(catlas::analyse(*l.model, l.pose));
}

void BM_AnalyseLifted(benchmark::State& state) {
  Loaded& l = example(int(state.range(0)));
  catlas::Pose p = l.pose;
  p.translation().z() += 0.3;
  for (auto _ : state) benchmark::DoNotOptimize(catlas::analyse(*l.model, p));
}

void BM_RealiseSeed(benchmark::State& state) {
  Loaded& l = example(int(state.range(0)));
  catlas::RealiseOptions one;
  one.starts = 1;
  const catlas::Pose start = catlas::poseFromVector(*l.scene.seeds[0].pose);
  for (auto _ : state) benchmark::DoNotOptimize(catlas::realise(*l.model, l.seed, start, one));
}

}  // namespace

BENCHMARK(BM_AnalyseAtSeed)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyseLifted)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RealiseSeed)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
