// One compliant step, one obstacle-trace call, and generation (the seed's expansion, and whole graphs):
// the units a generation run is made of, timed on the paper's examples and the tracer's test obstacle.
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "contact/analyse.h"
#include "contact/realise.h"
#include "graph/generator.h"
#include "io/scene_file.h"
#include "motion/compliant_motion.h"
#include "motion/obstacle_tracing.h"

namespace {

using catlas::bench::Loaded;
using catlas::bench::scene;

// One step of sliding in the seed's CF: a target one step length away along B's x axis, projected back
// onto the CF and analysed (what every motion of Sec. 4.3 is made of).
void BM_CompliantStep(benchmark::State& state) {
  Loaded& l = scene(int(state.range(0)));
  const catlas::StepSize step = catlas::stepSizeFor(*l.model, catlas::GenerationParameters{});
  const catlas::Analysis here = catlas::analyse(*l.model, l.pose);
  catlas::Pose target = l.pose;
  target.translation().x() += step.length;
  bool ok = true;
  for (auto _ : state) {
    const catlas::StepResult r = catlas::compliantStep(*l.model, l.seed, target, &here);
    ok = ok && r.ok;
    benchmark::DoNotOptimize(r);
  }
  if (!ok) state.SkipWithError("the step did not keep the seed's CF");
}

// One traceFrom (Alg. 2) on the tracer's test obstacle: the unit sphere on the floor, from x = -2.5 to
// the post's far side, x = +2.5 (blocked by the post, so it traces around it).
void BM_ObstacleTrace(benchmark::State& state) {
  static const catlas::Scene s = catlas::loadSceneFile(std::string(CATLAS_FIXTURES_DIR) + "/sphere_by_post.scene.yaml");
  static const catlas::ContactModel m(s.a, s.b, s.tolerance);
  auto at = [](double x) {
    catlas::Pose p = catlas::Pose::Identity();
    p.translation() = catlas::Vec3(x, 0, 1);
    return p;
  };
  catlas::TraceProblem pb;
  pb.model = &m;
  pb.keep = catlas::analyse(m, at(-2.5)).cf;
  pb.target = pb.keep;
  pb.goal = at(2.5);
  pb.step.length = 0.2;
  pb.step.angular = 3.14159265358979323846 / 24;
  const catlas::TracePoint start{at(-2.5), catlas::analyse(m, at(-2.5))};
  long steps = 0;
  for (auto _ : state) {
    const catlas::TraceResult r = catlas::traceFrom(pb, start);
    steps += long(r.path.size());
    benchmark::DoNotOptimize(r);
  }
  state.counters["poses"] = benchmark::Counter(double(steps), benchmark::Counter::kAvgIterations);
}

// Generation: range(1) = 1 stops after the seed's expansion (its LN graph's first ring), 0 runs to the end.
void BM_Generate(benchmark::State& state) {
  Loaded& l = scene(int(state.range(0)));
  const bool firstRingOnly = state.range(1) == 1;
  long states = 0, calls = 0;
  for (auto _ : state) {
    const catlas::ContactModel model(l.scene.a, l.scene.b, l.scene.tolerance);  // a fresh call counter
    catlas::GenerationControl control;
    if (firstRingOnly) control.progress = [&](const catlas::GenerationProgress&, const catlas::ContactGraph&) { control.cancel = true; };
    catlas::GenerationParameters params;
    params.angularStep = l.scene.steps.angular;
    params.parametricStep = l.scene.steps.parametric;
    params.faceParametric = l.scene.steps.faceParametric;
    params.faceAngular = l.scene.steps.faceAngular;
    params.tolerance = l.scene.tolerance;
    params.threads = 1;
    const std::vector<catlas::SeedState> seeds{{l.seed, catlas::poseFromVector(*l.scene.seeds[0].pose)}};
    const catlas::ContactGraph g = catlas::generateGraph(model, seeds, params, &control);
    states = long(g.states.size()), calls = g.stats.analyseCalls;
  }
  state.counters["states"] = double(states);
  state.counters["analyse_calls"] = double(calls);
}

}  // namespace

// 1-3: the paper's examples; 4: sphere on slab; 5: cube on slab.
BENCHMARK(BM_CompliantStep)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ObstacleTrace)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Generate)->ArgsProduct({{1, 2, 3, 4}, {1}})->Iterations(1)->Unit(benchmark::kSecond);
// Whole graphs take minutes: run.sh leaves them out unless CATLAS_BENCH_WHOLE=1.
BENCHMARK(BM_Generate)->ArgsProduct({{1, 2, 3, 4, 5}, {0}})->Iterations(1)->Unit(benchmark::kSecond);
