// Helper of the kill-during-save test (test_kill_during_save.cpp): saves a project again and again to
// one path, printing "saved K" after each save returned, until it is killed.
//   bundle_save_stress bundle BASE DIR FIRST   -> DIR/project.catlas, written by writeBundle (QSaveFile)
//   bundle_save_stress autosave BASE DIR FIRST -> DIR/autosave.catlas, through Autosave (lock, then saves)
// BASE is a bundle to start from; versions FIRST, FIRST+1, ... (stress_project.h). Prints "ready"
// once set up; exit 3 when the autosave lock cannot be taken (a killed predecessor's lock must be
// seen as stale).
#include <QCoreApplication>
#include <QDir>
#include <cstdio>

#include "autosave.h"
#include "stress_project.h"

using namespace catlas::ui;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("bundle_save_stress"));
  const QStringList args = QCoreApplication::arguments();
  if (args.size() != 5 || (args[1] != QLatin1String("bundle") && args[1] != QLatin1String("autosave"))) {
    std::fprintf(stderr, "usage: bundle_save_stress bundle|autosave BASE DIR FIRST\n");
    return 2;
  }
  BundleContents base, version;
  QString error;
  if (!readBundle(args[2], base, &error)) {
    std::fprintf(stderr, "bundle_save_stress: %s\n", qPrintable(error));
    return 2;
  }
  const QString dir = args[3];
  int k = args[4].toInt();
  Autosave autosave(dir, [&](const QString& path, QString* e) { return writeBundle(path, version, e); });
  const bool viaAutosave = args[1] == QLatin1String("autosave");
  if (viaAutosave && !autosave.claim()) {
    std::fprintf(stderr, "bundle_save_stress: the autosave lock is held\n");
    return 3;
  }
  const QString bundle = QDir(dir).filePath(QStringLiteral("project.catlas"));
  std::printf("ready\n");
  std::fflush(stdout);
  for (;; ++k) {
    version = test::stressVersion(base, k);
    const bool ok = viaAutosave ? autosave.saveNow() : writeBundle(bundle, version, &error);
    if (!ok) {
      std::fprintf(stderr, "bundle_save_stress: %s\n", qPrintable(viaAutosave ? autosave.lastError() : error));
      return 1;
    }
    std::printf("saved %d\n", k);
    std::fflush(stdout);
  }
}
