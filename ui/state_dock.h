#pragma once
// The "State" dock: the shown state's CF (as recorded by the graph or seed, and as analyse() finds it
// at the pose), its contact DOF, the pose, and every contact region with its points and normal.
// Below, the hand-check of a graph state: confirmed / rejected / unreviewed and a note; "Apply"
// asks the window to record it (an undoable edit).
#include <QDockWidget>
#include <optional>

#include "contact/analyse.h"
#include "review_marks.h"
#include "scene_document.h"

class QComboBox;
class QGroupBox;
class QLineEdit;
class QPushButton;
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
  int shownStateId() const { return stateId_; }
  // Fills the review controls with the shown state's mark (enabled only for a graph state).
  void setReviewMark(const ReviewMark& mark);
  QComboBox* reviewStatusBox() const { return reviewStatus_; }
  QLineEdit* reviewNoteEdit() const { return reviewNote_; }
  QPushButton* reviewApplyButton() const { return reviewApply_; }

 Q_SIGNALS:
  void reviewRequested(int stateId, catlas::ui::ReviewStatus status, const QString& note);

 private:
  void addRow(const QString& property, const QString& value);
  void addContacts(const Analysis& analysis, const SceneDocument& doc);
  QTreeWidget* tree_;
  QGroupBox* review_;
  QComboBox* reviewStatus_;
  QLineEdit* reviewNote_;
  QPushButton* reviewApply_;
  QString title_, cf_;
  int stateId_ = -1;
};

}  // namespace catlas::ui
