#pragma once
// Undoable authoring edits (QUndoCommand per user action, as in Tiled's editor): adding or removing
// a seed, setting a state's review mark, changing the generation settings. Each command edits the window's data through the
// references it is given and then calls `changed` so the window refreshes views and saves; the
// commands know nothing of widgets.
#include <QObject>
#include <QUndoCommand>
#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "graph/contact_graph.h"
#include "review_marks.h"
#include "seed_list.h"

namespace catlas::ui {

// Inserts (insert = true) or removes the seed at index; undo does the opposite.
class SeedEditCommand : public QUndoCommand {
 public:
  SeedEditCommand(const QString& text, std::vector<SeedEntry>& seeds, int index, std::optional<SeedEntry> inserted,
                  std::function<void()> changed);
  void redo() override;
  void undo() override;

 private:
  void insert();
  void erase();
  std::vector<SeedEntry>& seeds_;
  int index_;
  bool inserts_;
  SeedEntry entry_;  // the inserted seed, or the removed one once redo ran
  std::function<void()> changed_;
};

class ReviewMarkCommand : public QUndoCommand {
 public:
  ReviewMarkCommand(ReviewMarks& marks, int stateId, ReviewMark after, std::function<void(int)> changed);
  void redo() override;
  void undo() override;

 private:
  ReviewMarks& marks_;
  int stateId_;
  ReviewMark before_, after_;
  std::function<void(int)> changed_;
};

// Replaces the generation settings (e.g. the step sizes the Step size dock proposes); undo restores them.
class GenerationSettingsCommand : public QUndoCommand {
 public:
  GenerationSettingsCommand(const QString& text, GenerationParameters& settings, GenerationParameters after,
                            std::function<void()> changed);
  void redo() override;
  void undo() override;

 private:
  GenerationParameters& settings_;
  GenerationParameters before_, after_;
  std::function<void()> changed_;
};

}  // namespace catlas::ui
