#include "step_size_dock.h"

#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>

namespace catlas::ui {
namespace {

QString amount(const DimensionRange& r, double v) {
  return r.angular ? QStringLiteral("%1\u00b0").arg(v * 180 / M_PI, 0, 'f', 2) : QString::number(v, 'g', 4);
}

QString stops(const DimensionRange& r) {
  return QStringLiteral("%1 / %2").arg(QString::fromStdString(toString(r.stopNegative)),
                                       QString::fromStdString(toString(r.stopPositive)));
}

}  // namespace

StepSizeDock::StepSizeDock(QWidget* parent) : QDockWidget(tr("Step size"), parent) {
  setObjectName(QStringLiteral("StepSizeDock"));
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  subject_ = new QLabel(tr("Show a state (ideally A mated in the narrowest concave region), then Measure."));
  subject_->setWordWrap(true);
  table_ = new QTableWidget(6, 4);
  table_->setHorizontalHeaderLabels({tr("Dimension"), tr("\u2212 way"), tr("+ way"), tr("Stopped by (\u2212 / +)")});
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  proposal_ = new QLabel;
  proposal_->setWordWrap(true);
  current_ = new QLabel;
  measure_ = new QPushButton(tr("Measure"));
  apply_ = new QPushButton(tr("Apply"));
  apply_->setToolTip(tr("Put the proposed steps into the generation settings (undoable)"));
  apply_->setEnabled(false);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(measure_);
  buttons->addWidget(apply_);
  layout->addWidget(subject_);
  layout->addWidget(table_);
  layout->addWidget(proposal_);
  layout->addWidget(current_);
  layout->addLayout(buttons);
  setWidget(body);
  connect(measure_, &QPushButton::clicked, this, &StepSizeDock::measureRequested);
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (measurement_) Q_EMIT applyRequested(measurement_->proposedAngular, measurement_->proposedParametric);
  });
  connect(&watcher_, &QFutureWatcher<StepSizeMeasurement>::finished, this, [this] {
    measurement_ = watcher_.result();
    showMeasurement();
    measure_->setEnabled(true);
    Q_EMIT finished();
  });
}

void StepSizeDock::measure(const ContactModel& model, const ContactFormation& cf, const Pose& pose, const QString& title) {
  if (watcher_.isRunning()) return;
  measurement_.reset();
  apply_->setEnabled(false);
  measure_->setEnabled(false);
  subject_->setText(tr("Measuring from %1\u2026").arg(title));
  // The model is the open document's, which the window keeps alive (it waits for this before
  // replacing the document); cf and pose are copied.
  title_ = title;
  watcher_.setFuture(QtConcurrent::run([&model, cf, pose] { return measureStepSizes(model, cf, pose); }));
}

void StepSizeDock::setCurrentSettings(const GenerationParameters& p) {
  current_->setText(tr("Current: angular %1\u00b0, parametric %2").arg(p.angularStep * 180 / M_PI, 0, 'f', 3).arg(p.parametricStep, 0, 'g', 4));
}

void StepSizeDock::clear() {
  watcher_.waitForFinished();
  measurement_.reset();
  table_->clearContents();
  proposal_->clear();
  apply_->setEnabled(false);
}

QString StepSizeDock::proposalText() const { return proposal_->text(); }

void StepSizeDock::showMeasurement() {
  table_->clearContents();
  subject_->setText(tr("Ranges from %1 (task frame at the contact centroid, z along the contact normal)").arg(title_));
  if (!measurement_->ok) {
    proposal_->setText(tr("Cannot measure: %1").arg(QString::fromStdString(measurement_->message)));
    return;
  }
  for (int row = 0; row < 6; ++row) {
    const DimensionRange& r = measurement_->ranges[size_t(row)];
    const QString name = QString::fromStdString(r.name) + (r.angular ? tr(" (rotation)") : row == 2 ? tr(" (normal)") : tr(" (plane)"));
    const QStringList cells{name, amount(r, r.negative), amount(r, r.positive), stops(r)};
    for (int c = 0; c < 4; ++c) table_->setItem(row, c, new QTableWidgetItem(cells[c]));
  }
  const StepSizeMeasurement& m = *measurement_;
  proposal_->setText(tr("Smallest free range: %1\u00b0 (rotation), %2 (translation). Proposed steps: angular %3\u00b0, "
                        "parametric %4 (half the smallest range, at most the paper's \u03c0/24 and 1/25); %5 analyse calls.")
                         .arg(m.smallestAngular * 180 / M_PI, 0, 'f', 2)
                         .arg(m.smallestLength, 0, 'g', 4)
                         .arg(m.proposedAngular * 180 / M_PI, 0, 'f', 3)
                         .arg(m.proposedParametric, 0, 'g', 4)
                         .arg(m.analyseCalls));
  apply_->setEnabled(true);
}

}  // namespace catlas::ui
