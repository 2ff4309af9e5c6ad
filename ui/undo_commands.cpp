#include "undo_commands.h"

namespace catlas::ui {

SeedEditCommand::SeedEditCommand(const QString& text, std::vector<SeedEntry>& seeds, int index,
                                 std::optional<SeedEntry> inserted, std::function<void()> changed)
    : QUndoCommand(text), seeds_(seeds), index_(index), inserts_(inserted.has_value()),
      entry_(inserted.value_or(SeedEntry{})), changed_(std::move(changed)) {}

void SeedEditCommand::insert() {
  const int at = std::clamp(index_, 0, int(seeds_.size()));
  seeds_.insert(seeds_.begin() + at, entry_);
}

void SeedEditCommand::erase() {
  if (index_ < 0 || index_ >= int(seeds_.size())) return;  // the list changed under us: nothing to do
  entry_ = seeds_[size_t(index_)];
  seeds_.erase(seeds_.begin() + index_);
}

void SeedEditCommand::redo() {
  inserts_ ? insert() : erase();
  changed_();
}

void SeedEditCommand::undo() {
  inserts_ ? erase() : insert();
  changed_();
}

ReviewMarkCommand::ReviewMarkCommand(ReviewMarks& marks, int stateId, ReviewMark after, std::function<void(int)> changed)
    : QUndoCommand(QObject::tr("Mark state %1 %2").arg(stateId).arg(reviewStatusName(after.status))), marks_(marks),
      stateId_(stateId), before_(marks.mark(stateId)), after_(std::move(after)), changed_(std::move(changed)) {}

void ReviewMarkCommand::redo() {
  marks_.setMark(stateId_, after_);
  changed_(stateId_);
}

void ReviewMarkCommand::undo() {
  marks_.setMark(stateId_, before_);
  changed_(stateId_);
}

GenerationSettingsCommand::GenerationSettingsCommand(const QString& text, GenerationParameters& settings,
                                                     GenerationParameters after, std::function<void()> changed)
    : QUndoCommand(text), settings_(settings), before_(settings), after_(std::move(after)), changed_(std::move(changed)) {}

void GenerationSettingsCommand::redo() {
  settings_ = after_;
  changed_();
}

void GenerationSettingsCommand::undo() {
  settings_ = before_;
  changed_();
}

}  // namespace catlas::ui
