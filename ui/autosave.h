#pragma once
// Autosave and crash recovery. While a project has unsaved authoring edits, it is written (atomically,
// as a normal bundle) to autosave.catlas in a per-user folder (QStandardPaths::AppLocalDataLocation):
// every `intervalMs` (QSettings autosave/intervalSeconds, default 120 s) and `debounceMs` after each
// edit (autosave/debounceMs, default 2000), so a burst of edits is one write. A clean exit deletes it;
// so does an explicit save (the saved bundle is then newer). A process that dies leaves it behind,
// and the next start offers it for recovery when it is newer than the last explicit save.
//
// One instance owns the autosave at a time: a QLockFile beside it (autosave.lock) held while the
// window lives. QLockFile sees the lock of a killed process as stale (its PID is gone), so a crash
// never blocks recovery; a second running instance simply has no autosave (said in the status bar).
#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>

namespace catlas::ui {

class Autosave : public QObject {
  Q_OBJECT
 public:
  // write(path, error) writes the current project to path (atomically) or returns false.
  using Writer = std::function<bool(const QString& path, QString* error)>;

  Autosave(QString directory, Writer write, QObject* parent = nullptr);
  ~Autosave() override;

  static QString defaultDirectory();  // AppLocalDataLocation (created when missing)
  // Takes the lock; false when another live instance holds it (then nothing is ever written).
  bool claim();
  bool claimed() const { return lock_ && lock_->isLocked(); }
  QString path() const;  // <directory>/autosave.catlas

  // The autosave a dead session left, when this instance owns the lock, the file exists and it is
  // newer than lastExplicitSave (an invalid time: never saved). Call after claim().
  std::optional<QString> recoverable(const QDateTime& lastExplicitSave) const;

  void setIntervals(int intervalMs, int debounceMs);
  int intervalMs() const { return interval_.interval(); }
  int debounceMs() const { return debounce_.interval(); }
  bool dirty() const { return dirty_; }

  void markDirty();  // an authoring edit: write after the debounce (and on the next interval tick)
  // Nothing to recover (saved, another project opened, a clean exit): the file is deleted if this
  // session wrote it. A dead session's file that was not recovered ("Later") is left for a later start
  // (until this session autosaves over it).
  void markClean();
  void discard() { markClean(); }
  void adopt() { ownsFile_ = true; }  // the dead session's file was recovered: it is this session's now
  void removeFile();  // "Discard" in the recovery offer: deleted whoever wrote it
  bool saveNow();    // writes if claimed (dirty or not); false and lastError() on failure
  QString lastError() const { return lastError_; }

 Q_SIGNALS:
  void saved(const QString& path);
  void failed(const QString& message);

 private:
  void tick();
  QString directory_;
  Writer write_;
  std::unique_ptr<QLockFile> lock_;
  QTimer interval_, debounce_;
  bool dirty_ = false;
  bool ownsFile_ = false;  // the file on disk was written (or recovered) by this session
  QString lastError_;
};

}  // namespace catlas::ui
