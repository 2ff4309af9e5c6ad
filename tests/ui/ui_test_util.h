#pragma once
// Helpers shared by the GUI test files: sample and fixture paths, whole-file reads and writes, and a
// catcher that closes the next message box (so a test can assert on a dialog without blocking).
#include <QApplication>
#include <QFile>
#include <QAbstractButton>
#include <QMessageBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

namespace catlas::ui::test {

inline QString samplePath(const QString& name) { return QStringLiteral(CATLAS_SAMPLES_DIR "/%1/scene.yaml").arg(name); }
inline QString fixturePath(const QString& name) { return QStringLiteral(CATLAS_FIXTURES_DIR "/%1").arg(name); }
// A graph `catlas generate samples/sphere_on_slab/scene.yaml` wrote (states with recorded arc motions).
inline QString sphereGraphPath() { return QStringLiteral(CATLAS_UI_FIXTURES_DIR "/sphere_on_slab.graph.json"); }

inline QByteArray readFile(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline void writeFile(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

// A copy of the sphere graph fixture in dir: marking it must not write a sidecar beside the fixture.
inline QString copiedGraph(const QTemporaryDir& dir) {
  const QString path = dir.filePath(QStringLiteral("graph.json"));
  QFile::copy(sphereGraphPath(), path);
  return path;
}

inline QPushButton* buttonNamed(QWidget* parent, const QString& text) {
  for (QPushButton* b : parent->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

// Closes the next message box that appears and records its text. Polling stops when the catcher goes
// out of scope (its timers belong to `guard`), so a catcher that saw no box cannot take a later one.
struct MessageBoxCatcher {
  QString text;
  bool seen = false;
  QMessageBox::StandardButton answer = QMessageBox::NoButton;  // the button to press; none: just close the box
  QObject guard;
  void arm() {
    QTimer::singleShot(50, &guard, [this] { poll(); });
  }
  void poll() {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      text = box->text();
      seen = true;
      if (QAbstractButton* button = box->button(answer)) button->click();
      else box->done(QMessageBox::Ok);
      return;
    }
    QTimer::singleShot(50, &guard, [this] { poll(); });
  }
};

}  // namespace catlas::ui::test
