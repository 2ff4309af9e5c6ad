#pragma once
// The "Seeds" dock: the seed states (the scene's and the user's), whether each was realised, and
// buttons to add the shown state, add a typed CF, remove the selected seed, or find seeds by
// sampling (graph/audit.h's automaticSeeds, on a worker thread: a few seconds on the examples).
#include <QDockWidget>
#include <QFutureWatcher>

#include "graph/audit.h"
#include "seed_list.h"

class QListWidget;
class QPushButton;

namespace catlas::ui {

class SeedsDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit SeedsDock(QWidget* parent = nullptr);
  void setSeeds(const std::vector<SeedEntry>& seeds, const SceneDocument* doc);
  int seedCount() const;
  int currentSeed() const;
  void setCurrentSeed(int index);
  // Samples contacts of the model and settles them (count seeds, the most constrained); emits
  // seedsFound when done. The model must outlive the search: call cancelFinding() before it goes.
  void findSeeds(const ContactModel& model, int count);
  bool isFinding() const { return finder_.isRunning(); }
  // Waits for a running search and drops its result (the document it was for is going).
  void cancelFinding();

 Q_SIGNALS:
  void seedActivated(int index);
  void addShownStateRequested();
  void addTypedCfRequested(const QString& cfText);
  void removeRequested(int index);
  void findSeedsRequested();
  void seedsFound(const std::vector<catlas::SampledCF>& seeds);

 private:
  void askForCf();
  QListWidget* list_;
  QPushButton* addShown_;
  QPushButton* addTyped_;
  QPushButton* remove_;
  QPushButton* find_;
  QFutureWatcher<std::vector<SampledCF>> finder_;
  int epoch_ = 0, searchEpoch_ = 0;  // a search's result counts only for the document it started on
};

}  // namespace catlas::ui
