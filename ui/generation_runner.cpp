#include "generation_runner.h"

#include <QtConcurrent/QtConcurrentRun>
#include <chrono>

namespace catlas::ui {

namespace {
constexpr auto kSnapshotInterval = std::chrono::milliseconds(250);
}

struct GenerationRunner::Job {
  std::shared_ptr<const SceneDocument> doc;  // the scene the run was started on
  // The worker's own copy of the objects and its own model: formula evaluation keeps state, so the
  // GUI thread's analyse() (live CF, picking) must never share objects with the worker.
  std::unique_ptr<Scene> scene;
  std::unique_ptr<ContactModel> model;
  std::vector<SeedState> seeds;
  GenerationParameters parameters;
  std::shared_ptr<const ContactGraph> resumeFrom;
  ResumeOptions resumeOptions;
  GenerationControl control;
  std::chrono::steady_clock::time_point lastSnapshot{};
  GenerationProgress lastProgress;
};

GenerationRunner::GenerationRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<catlas::ui::GraphSnapshot>();
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &GenerationRunner::onWorkerFinished);
}

GenerationRunner::~GenerationRunner() {
  cancel();
  waitForFinished();
}

bool GenerationRunner::start(std::shared_ptr<const SceneDocument> doc, std::vector<SeedState> seeds,
                             GenerationParameters parameters, std::shared_ptr<const ContactGraph> resumeFrom,
                             ResumeOptions resumeOptions) {
  if (isRunning() || !doc) return false;
  auto job = std::make_shared<Job>();
  job->doc = std::move(doc);
  job->seeds = std::move(seeds);
  job->parameters = std::move(parameters);
  job->resumeFrom = std::move(resumeFrom);
  job->resumeOptions = resumeOptions;
  job->control.progress = [this, raw = job.get()](const GenerationProgress& p, const ContactGraph& g) {
    reportProgress(*raw, p, g);
  };
  job_ = job;
  watcher_.setFuture(QtConcurrent::run([this, job] { return run(job); }));
  return true;
}

GenerationRunner::Outcome GenerationRunner::run(const std::shared_ptr<Job>& job) {
  try {
    job->scene = std::make_unique<Scene>(job->doc->scene());
    job->model = std::make_unique<ContactModel>(job->scene->a, job->scene->b, job->scene->tolerance);
    auto graph = std::make_shared<ContactGraph>(
        job->resumeFrom ? resumeGraph(*job->model, *job->resumeFrom, job->seeds, job->parameters, &job->control, job->resumeOptions)
                        : generateGraph(*job->model, job->seeds, job->parameters, &job->control));
    GenerationProgress p = job->lastProgress;
    p.states = int(graph->states.size());
    p.hypotheses = graph->stats.hypothesized;
    p.elapsed = graph->stats.seconds;
    return {std::move(graph), p, {}};
  } catch (const std::exception& e) {
    return {nullptr, job->lastProgress, QString::fromStdString(e.what())};
  }
}

// On the worker thread: copy the graph (throttled) and queue it to the GUI thread.
void GenerationRunner::reportProgress(Job& job, const GenerationProgress& p, const ContactGraph& g) {
  const bool newPhase = p.phase != job.lastProgress.phase;  // shown at once, however soon after the last
  job.lastProgress = p;
  const auto now = std::chrono::steady_clock::now();
  if (!newPhase && now - job.lastSnapshot < kSnapshotInterval) return;
  job.lastSnapshot = now;
  Q_EMIT progressed(GraphSnapshot{std::make_shared<const ContactGraph>(g), p});
}

void GenerationRunner::onWorkerFinished() {
  const Outcome outcome = watcher_.result();
  job_.reset();
  if (!outcome.graph) {
    Q_EMIT failed(outcome.error);
    return;
  }
  Q_EMIT finished(GraphSnapshot{outcome.graph, outcome.progress});
}

void GenerationRunner::cancel() {
  if (job_) job_->control.cancel = true;
}

bool GenerationRunner::isRunning() const { return job_ != nullptr; }

void GenerationRunner::waitForFinished() { watcher_.waitForFinished(); }

}  // namespace catlas::ui
