#pragma once
// The "Plan" dock: choose a start and a goal state (or set them from a node's context menu in the
// graph view), then "Find path" asks for the shortest sequence of transitions between them; the
// window highlights it and plays its motions one after another. The dock only holds the choice.
#include <QDockWidget>
#include <utility>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;

namespace catlas::ui {

class PlanDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit PlanDock(QWidget* parent = nullptr);

  // The states to choose from: (state id, label) pairs, in graph order. Resets the result.
  void setStates(const std::vector<std::pair<int, QString>>& states);
  void setStart(int stateId);
  void setGoal(int stateId);
  int start() const;  // -1 when none
  int goal() const;
  void setResult(const QString& text);
  QString result() const;
  QPushButton* findButton() const { return find_; }

 Q_SIGNALS:
  void planRequested(int start, int goal);

 private:
  QComboBox* start_;
  QComboBox* goal_;
  QPushButton* find_;
  QLabel* result_;
};

}  // namespace catlas::ui
