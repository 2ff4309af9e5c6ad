#pragma once
// The "Step size" dock (Sec. 4.6): Measure runs core's measureStepSizes from the shown state (on a
// worker thread: a few hundred compliant steps), the table shows how far A moves along each
// task-frame dimension each way before the CF changes (and why it stopped), and below it the proposed
// angular and parametric steps beside the current ones; Apply asks the window to put the proposal
// into the generation settings (an undoable edit).
#include <QDockWidget>
#include <QFutureWatcher>
#include <optional>

#include "graph/contact_graph.h"
#include "motion/step_size.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace catlas::ui {

class StepSizeDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit StepSizeDock(QWidget* parent = nullptr);
  // Measures from pose (where cf holds) in the background; finished() follows.
  void measure(const ContactModel& model, const ContactFormation& cf, const Pose& pose, const QString& stateTitle);
  bool isMeasuring() const { return watcher_.isRunning(); }
  void setCurrentSettings(const GenerationParameters& p);
  const std::optional<StepSizeMeasurement>& measurement() const { return measurement_; }
  void clear();
  QTableWidget* table() const { return table_; }
  QPushButton* measureButton() const { return measure_; }
  QPushButton* applyButton() const { return apply_; }
  QString proposalText() const;

 Q_SIGNALS:
  void measureRequested();
  void applyRequested(double angularStep, double parametricStep);
  void finished();

 private:
  void showMeasurement();
  QLabel* subject_;
  QTableWidget* table_;
  QLabel* proposal_;
  QLabel* current_;
  QPushButton* measure_;
  QPushButton* apply_;
  QString title_;
  QFutureWatcher<StepSizeMeasurement> watcher_;
  std::optional<StepSizeMeasurement> measurement_;
};

}  // namespace catlas::ui
