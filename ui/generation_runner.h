#pragma once
// Background generation: core's generateGraph on a worker thread (QtConcurrent) with a
// GenerationControl. The progress callback runs on the worker; it copies the graph so far (at most a
// few times a second) and hands the copy to the GUI thread through a queued signal, never touching a
// widget. The job holds the SceneDocument (and so the ContactModel) until the worker has returned.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "graph/generator.h"
#include "scene_document.h"

namespace catlas::ui {

struct GraphSnapshot {
  std::shared_ptr<const ContactGraph> graph;
  GenerationProgress progress;
};

class GenerationRunner : public QObject {
  Q_OBJECT
 public:
  explicit GenerationRunner(QObject* parent = nullptr);
  ~GenerationRunner() override;  // cancels a running job and waits for the worker

  // False when a job is already running. With resumeFrom (a partial graph of this scene), the job goes
  // on with it (resumeGraph) instead of starting afresh.
  bool start(std::shared_ptr<const SceneDocument> doc, std::vector<SeedState> seeds, GenerationParameters parameters,
             std::shared_ptr<const ContactGraph> resumeFrom = nullptr, ResumeOptions resumeOptions = {});
  void cancel();
  bool isRunning() const;
  void waitForFinished();  // blocks; for shutdown and batch use

 Q_SIGNALS:
  // Queued from the worker thread: the graph so far.
  void progressed(const catlas::ui::GraphSnapshot& snapshot);
  // On the GUI thread: the final graph (partial when cancelled).
  void finished(const catlas::ui::GraphSnapshot& snapshot);
  void failed(const QString& message);

 private:
  struct Job;
  struct Outcome {
    std::shared_ptr<const ContactGraph> graph;
    GenerationProgress progress;
    QString error;
  };
  Outcome run(const std::shared_ptr<Job>& job);
  void reportProgress(Job& job, const GenerationProgress& p, const ContactGraph& g);
  void onWorkerFinished();

  std::shared_ptr<Job> job_;
  QFutureWatcher<Outcome> watcher_;
};

}  // namespace catlas::ui

Q_DECLARE_METATYPE(catlas::ui::GraphSnapshot)
