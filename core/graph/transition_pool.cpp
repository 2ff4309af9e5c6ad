#include "graph/transition_pool.h"

#include <chrono>

#include "contact/analyse.h"

namespace catlas {

TransitionPool::TransitionPool(const ContactModel& m, const TransitionSettings& settings, int workers)
    : m_(m), settings_(settings) {
  for (int t = 0; t < workers; ++t) threads_.emplace_back([this] { workerLoop(); });
}

TransitionPool::~TransitionPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    pending_.clear();
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void TransitionPool::submit(const GraphState& node, std::vector<Hypothesis> hyps) {
  {
    std::lock_guard lock(mutex_);
    NodeWork& w = nodes_[node.id];
    w.from = node;
    w.transitions.assign(hyps.size(), TransitionResult{});
    w.remaining = hyps.size();
    for (size_t k = 0; k < hyps.size(); ++k) pending_.push_back({node.id, k});
    w.hyps = std::move(hyps);
  }
  changed_.notify_all();
}

void TransitionPool::run(const Task& t, std::unique_lock<std::mutex>& lock) {
  NodeWork& w = nodes_.at(t.node);  // stays valid: only take() erases it, after its last task
  lock.unlock();
  TransitionResult r;
  if (!cancelled()) {
    // The cost includes the state's CF curve for the hypothesis whose thread traces it.
    const std::uint64_t calls = analyseCallsOnThisThread();
    const auto start = std::chrono::steady_clock::now();
    if (w.from.dof == 1 && !w.hyps[t.k].removal)
      std::call_once(w.curveTraced, [&] { w.curve = std::make_unique<CfCurve>(traceCfCurve(m_, w.from, settings_)); });
    r = findTransition(m_, w.from, w.hyps[t.k], settings_, w.curve.get());
    r.analyseCalls = analyseCallsOnThisThread() - calls;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  lock.lock();
  w.transitions[t.k] = std::move(r);
  --w.remaining;
  changed_.notify_all();
}

void TransitionPool::workerLoop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !pending_.empty(); });
    if (stopping_) return;
    const Task t = pending_.front();
    pending_.pop_front();
    run(t, lock);
  }
}

TransitionPool::Results TransitionPool::take(int node) {
  std::unique_lock lock(mutex_);
  NodeWork& w = nodes_.at(node);
  while (w.remaining > 0) {
    // The head node's tasks are the oldest pending ones: help with them rather than wait.
    if (!pending_.empty() && pending_.front().node == node) {
      const Task t = pending_.front();
      pending_.pop_front();
      run(t, lock);
    } else {
      changed_.wait(lock);
    }
  }
  Results out{std::move(w.hyps), std::move(w.transitions)};
  nodes_.erase(node);
  return out;
}

}  // namespace catlas
