#pragma once
// The "State" dock: the shown state's CF (as recorded by the graph or seed, and as analyse() finds it
// at the pose), its contact DOF, the pose, and every contact region with its points and normal.
#include <QDockWidget>
#include <optional>

#include "contact/analyse.h"
#include "scene_document.h"

class QTreeWidget;

namespace catlas::ui {

struct ShownState {
  QString title;                               // "state 4", "seed 1", ...
  int stateId = -1;                            // the graph state shown, -1 for seeds and motion frames
  std::optional<ContactFormation> recordedCf;  // the graph's or seed's CF
  int dof = -1;
  Pose pose = Pose::Identity();
  Analysis analysis;                           // analyse() at pose
};

class StateDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit StateDock(QWidget* parent = nullptr);
  void showState(const ShownState& state, const SceneDocument& doc);
  void clear();
  QString shownTitle() const { return title_; }
  QString shownCf() const { return cf_; }

 private:
  void addRow(const QString& property, const QString& value);
  void addContacts(const Analysis& analysis, const SceneDocument& doc);
  QTreeWidget* tree_;
  QString title_, cf_;
};

}  // namespace catlas::ui
