// One compliant step, one obstacle-trace call, and generation (the seed's expansion, and whole graphs):
// the units a generation run is made of, timed on the paper's examples and the tracer's test obstacle.
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "contact/analyse.h"
#include "contact/realise.h"
#include "graph/generator.h"
#include "graph/ln_hypothesis.h"
#include "io/scene_file.h"
#include "motion/cf_curve.h"
#include "motion/cf_roadmap.h"
#include "motion/compliant_motion.h"
#include "motion/obstacle_tracing.h"
#include "motion/step_size.h"
#include "motion/transition_motion.h"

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
    catlas::clearAnalyseMemo();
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
    catlas::clearAnalyseMemo();
    const catlas::TraceResult r = catlas::traceFrom(pb, start);
    steps += long(r.path.size());
    benchmark::DoNotOptimize(r);
  }
  state.counters["poses"] = benchmark::Counter(double(steps), benchmark::Counter::kAvgIterations);
}

// The roadmap (cf_roadmap.h) between two configurations of Example 2's {(eA2-P-eB1,1)} on two sides
// of B, which Alg. 1's straight / traced / screw test cannot join
// (tests/fixtures/example2_lower_rim_pair.poses). Counters: analyse() computations, path poses.
void BM_Roadmap(benchmark::State& state) {
  Loaded& l = scene(2);
  const std::vector<catlas::Pose> poses = catlas::readPoseRows(std::string(CATLAS_FIXTURES_DIR) + "/example2_lower_rim_pair.poses");
  const catlas::StepSize step = catlas::stepSizeFor(*l.model, catlas::GenerationParameters{});
  const catlas::Analysis a = catlas::analyse(*l.model, poses.at(0)), b = catlas::analyse(*l.model, poses.at(1));
  long calls = 0, length = 0;
  for (auto _ : state) {
    catlas::clearAnalyseMemo();
    const std::uint64_t before = catlas::analyseCallsOnThisThread();
    std::vector<catlas::Pose> path;
    const bool joined = catlas::cfConnectedByRoadmap(*l.model, a.cf, poses[0], a, poses[1], b, step, catlas::RoadmapBudget{}, nullptr, &path);
    if (!joined) state.SkipWithError("the roadmap did not join the pair");
    calls += long(catlas::analyseCallsOnThisThread() - before);
    length += long(path.size());
  }
  state.counters["analyse_calls"] = benchmark::Counter(double(calls), benchmark::Counter::kAvgIterations);
  state.counters["poses"] = benchmark::Counter(double(length), benchmark::Counter::kAvgIterations);
}

// The transition searches of one state's hypotheses (every 20th of them, in hypothesiseLN's order), on
// Example 3: range(0) = 1 the tipped 1-DOF state {(eA1-L-fB1,1),(fA1-PL-fB2,1),(vA1-P-fB3,1)} (its
// curve traced once and shared, as the generator does), 2 the 2-DOF state
// {(eA2-L-fB2,1),(vA1-P-fB3,1),(vA2-P-fB1,1)}. Counters: hypotheses searched, feasible ones,
// analyse() computations and memo hits per hypothesis.
void BM_StateHypotheses(benchmark::State& state) {
  Loaded& l = scene(3);
  const bool tipped = state.range(0) == 1;
  const catlas::ContactFormation cf = catlas::parseContactFormation(
      tipped ? "{(eA1-L-fB1,1),(fA1-PL-fB2,1),(vA1-P-fB3,1)}" : "{(eA2-L-fB2,1),(vA1-P-fB3,1),(vA2-P-fB1,1)}", l.scene.a, l.scene.b);
  const catlas::Pose start = catlas::poseFromVector(tipped ? std::array<double, 6>{0, 0, 0.251873, 0.099162, 0.099162, -1.568521}
                                                           : std::array<double, 6>{0, -0.002985205, 0.25187287, 0.09921602, 0.099066854, -1.567018654});
  const catlas::RealiseResult r = catlas::realise(*l.model, cf, start);
  if (!r.ok) {
    state.SkipWithError("the state was not realised");
    return;
  }
  catlas::GraphState from;
  from.cf = cf;
  from.pose = r.pose;
  from.regions = r.analysis.regions;
  from.dof = catlas::manifoldDof(*l.model, cf, r.pose, &r.analysis);
  catlas::TransitionSettings settings;
  settings.step = catlas::stepSizeFor(*l.model, catlas::GenerationParameters{});
  const std::vector<catlas::Hypothesis> hyps = catlas::hypothesiseLN(cf, l.scene.a, l.scene.b);
  long searched = 0, feasible = 0;
  std::uint64_t calls = 0, hits = 0;
  for (auto _ : state) {
    catlas::clearAnalyseMemo();
    const std::uint64_t c0 = l.model->analyseCalls.load(), h0 = l.model->analyseMemoHits.load();
    std::optional<catlas::CfCurve> curve;
    if (from.dof == 1) curve = catlas::traceCfCurve(*l.model, from, settings);
    for (size_t k = 0; k < hyps.size(); k += 20) {
      feasible += catlas::findTransition(*l.model, from, hyps[k], settings, curve ? &*curve : nullptr).feasible;
      ++searched;
    }
    calls += l.model->analyseCalls.load() - c0, hits += l.model->analyseMemoHits.load() - h0;
  }
  state.counters["hypotheses"] = benchmark::Counter(double(searched), benchmark::Counter::kAvgIterations);
  state.counters["feasible"] = benchmark::Counter(double(feasible), benchmark::Counter::kAvgIterations);
  state.counters["calls_per_hyp"] = double(calls) / double(std::max(searched, 1L));
  state.counters["memo_hits_per_hyp"] = double(hits) / double(std::max(searched, 1L));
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
BENCHMARK(BM_Roadmap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StateHypotheses)->DenseRange(1, 2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Generate)->ArgsProduct({{1, 2, 3, 4}, {1}})->Iterations(1)->Unit(benchmark::kSecond);
// Whole graphs take minutes: run.sh leaves them out unless CATLAS_BENCH_WHOLE=1.
BENCHMARK(BM_Generate)->ArgsProduct({{1, 2, 3, 4, 5}, {0}})->Iterations(1)->Unit(benchmark::kSecond);
