// The GUI test executable: every Qt Test class of the desktop tool, one after another, with private
// settings and data folders (QSettings, recent files, the autosave) so a run never sees the user's.
#include <QApplication>
#include <QTemporaryDir>

#include "ui_resources.h"

int runMainWindowTests(int argc, char** argv);
int runProjectTests(int argc, char** argv);
int runStateToolsTests(int argc, char** argv);

int main(int argc, char** argv) {
  QTemporaryDir settingsDir, dataDir;
  qputenv("XDG_CONFIG_HOME", settingsDir.path().toUtf8());
  qputenv("XDG_DATA_HOME", dataDir.path().toUtf8());
  qunsetenv("CATLAS_RECOVERY");
  catlas::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  catlas::ui::initApplication();
  int failed = 0;
  for (auto run : {runMainWindowTests, runProjectTests, runStateToolsTests}) failed += run(argc, argv);
  return failed;
}
