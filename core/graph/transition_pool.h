#pragma once
// Speculative transition searches for Algorithm 1. A node's hypotheses and their transition searches
// (Sec. 4.3-4.5) depend only on that node, never on the rest of the graph, so they can run as soon as
// the node is queued: worker threads search the queued nodes' hypotheses in queue order while the
// generating thread merges the head node's results into the graph (the CF-connectivity tests, which
// do depend on the graph). The merge still takes nodes and their hypotheses in order, so the graph is
// the same for any number of threads; the pipelining only keeps both cores busy across node
// boundaries, where a pool confined to one node's hypotheses idled.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "graph/ln_hypothesis.h"
#include "motion/cf_curve.h"
#include "motion/transition_motion.h"

namespace catlas {

class TransitionPool {
 public:
  // workers: threads besides the caller's (0: the caller does every search when it asks for results).
  TransitionPool(const ContactModel& m, const TransitionSettings& settings, int workers);
  ~TransitionPool();
  TransitionPool(const TransitionPool&) = delete;
  TransitionPool& operator=(const TransitionPool&) = delete;

  // Queue the searches of a node's hypotheses (its state is copied: the graph may grow meanwhile).
  void submit(const GraphState& node, std::vector<Hypothesis> hyps);
  // The node's hypotheses and, in the same order, their search results; the caller helps with the
  // searches still pending. The node is forgotten afterwards.
  struct Results {
    std::vector<Hypothesis> hyps;
    std::vector<TransitionResult> transitions;
  };
  Results take(int node);

 private:
  struct NodeWork {
    GraphState from;
    std::vector<Hypothesis> hyps;
    std::vector<TransitionResult> transitions;
    size_t remaining = 0;
    // A 1-DOF node's curve, traced by whichever of its tasks comes first, for all of them.
    std::once_flag curveTraced;
    std::unique_ptr<CfCurve> curve;
  };
  struct Task {
    int node;
    size_t k;
  };

  bool cancelled() const { return settings_.cancel && settings_.cancel->load(); }
  void workerLoop();
  // Runs one task with the lock released; returns with it held again.
  void run(const Task& t, std::unique_lock<std::mutex>& lock);

  const ContactModel& m_;
  const TransitionSettings& settings_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Task> pending_;          // not yet started, in queue order
  std::map<int, NodeWork> nodes_;      // map: a node's entry stays put while others come and go
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace catlas
