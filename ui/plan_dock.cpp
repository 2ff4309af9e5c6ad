#include "plan_dock.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>

namespace catlas::ui {

PlanDock::PlanDock(QWidget* parent)
    : QDockWidget(tr("Plan"), parent), start_(new QComboBox), goal_(new QComboBox),
      find_(new QPushButton(tr("Find path"))), result_(new QLabel) {
  setObjectName(QStringLiteral("PlanDock"));
  find_->setToolTip(tr("Shortest sequence of transitions (fewest arcs) from start to goal; its motions then play"));
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* content = new QWidget;
  auto* form = new QFormLayout(content);
  form->setContentsMargins(4, 2, 4, 2);
  form->addRow(tr("Start:"), start_);
  form->addRow(tr("Goal:"), goal_);
  form->addRow(find_);
  form->addRow(result_);
  setWidget(content);
  connect(find_, &QPushButton::clicked, this, [this] { Q_EMIT planRequested(start(), goal()); });
  setStates({});
}

void PlanDock::setStates(const std::vector<std::pair<int, QString>>& states) {
  for (QComboBox* box : {start_, goal_}) {
    box->clear();
    for (const auto& [id, label] : states) box->addItem(tr("%1: %2").arg(id).arg(label), id);
  }
  if (states.size() > 1) goal_->setCurrentIndex(int(states.size()) - 1);
  find_->setEnabled(states.size() > 1);
  result_->setText(states.empty() ? tr("Open or generate a graph to plan in it.") : QString());
}

void PlanDock::setStart(int stateId) { start_->setCurrentIndex(start_->findData(stateId)); }
void PlanDock::setGoal(int stateId) { goal_->setCurrentIndex(goal_->findData(stateId)); }
int PlanDock::start() const { return start_->currentIndex() < 0 ? -1 : start_->currentData().toInt(); }
int PlanDock::goal() const { return goal_->currentIndex() < 0 ? -1 : goal_->currentData().toInt(); }
void PlanDock::setResult(const QString& text) { result_->setText(text); }
QString PlanDock::result() const { return result_->text(); }

}  // namespace catlas::ui
