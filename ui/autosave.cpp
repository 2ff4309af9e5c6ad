#include "autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace catlas::ui {

Autosave::Autosave(QString directory, Writer write, QObject* parent)
    : QObject(parent), directory_(std::move(directory)), write_(std::move(write)) {
  interval_.setInterval(120 * 1000);
  debounce_.setInterval(2000);
  debounce_.setSingleShot(true);
  connect(&interval_, &QTimer::timeout, this, &Autosave::tick);
  connect(&debounce_, &QTimer::timeout, this, &Autosave::tick);
  interval_.start();
}

Autosave::~Autosave() = default;  // the lock is released; the file stays unless discard() ran

QString Autosave::defaultDirectory() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  QDir().mkpath(dir);
  return dir;
}

QString Autosave::path() const { return QDir(directory_).filePath(QStringLiteral("autosave.catlas")); }

bool Autosave::claim() {
  if (claimed()) return true;
  QDir().mkpath(directory_);
  lock_ = std::make_unique<QLockFile>(QDir(directory_).filePath(QStringLiteral("autosave.lock")));
  lock_->setStaleLockTime(0);  // never stale by age (a session may run for days); only when its PID is gone
  if (!lock_->tryLock(0)) {
    lock_.reset();
    return false;
  }
  // A session killed inside a save leaves QSaveFile's temporary (autosave.catlas.XXXXXX) behind. The
  // folder is ours and no other session writes it while we hold the lock: remove them.
  const QDir d(directory_);
  for (const QString& f : d.entryList({QStringLiteral("autosave.catlas.*")}, QDir::Files | QDir::Hidden))
    QFile::remove(d.filePath(f));
  return true;
}

std::optional<QString> Autosave::recoverable(const QDateTime& lastExplicitSave) const {
  if (!claimed()) return std::nullopt;  // another instance is alive and owns its autosave
  const QFileInfo info(path());
  if (!info.exists() || info.size() == 0) return std::nullopt;
  if (lastExplicitSave.isValid() && info.lastModified() <= lastExplicitSave) return std::nullopt;
  return info.absoluteFilePath();
}

void Autosave::setIntervals(int intervalMs, int debounceMs) {
  interval_.setInterval(std::max(intervalMs, 1000));
  debounce_.setInterval(std::max(debounceMs, 0));
}

void Autosave::markDirty() {
  dirty_ = true;
  debounce_.start();  // restarts: one write after the last edit of a burst
}

void Autosave::markClean() {
  dirty_ = false;
  debounce_.stop();
  if (claimed() && ownsFile_) removeFile();
}

void Autosave::removeFile() {
  if (claimed()) QFile::remove(path());
  ownsFile_ = false;
}

void Autosave::tick() {
  if (dirty_) saveNow();
}

bool Autosave::saveNow() {
  if (!claimed()) return false;
  QString error;
  if (!write_(path(), &error)) {
    lastError_ = error;
    Q_EMIT failed(error);
    return false;
  }
  dirty_ = false;
  ownsFile_ = true;
  Q_EMIT saved(path());
  return true;
}

}  // namespace catlas::ui
