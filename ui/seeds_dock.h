#pragma once
// The "Seeds" dock: the seed states (the scene's and the user's), whether each was realised, and
// buttons to add the shown state, add a typed CF, or remove the selected seed.
#include <QDockWidget>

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

 Q_SIGNALS:
  void seedActivated(int index);
  void addShownStateRequested();
  void addTypedCfRequested(const QString& cfText);
  void removeRequested(int index);

 private:
  void askForCf();
  QListWidget* list_;
  QPushButton* addShown_;
  QPushButton* addTyped_;
  QPushButton* remove_;
};

}  // namespace catlas::ui
