// GUI tests of the project as a whole: seeds and generation settings kept in the bundle, the autosave
// (written after edits, deleted on a clean exit or a save) and recovery after a crash.
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <memory>

#include "gui_session.h"
#include "io/scene_file.h"
#include "main_window.h"
#include "project_bundle.h"
#include "project_settings.h"
#include "seeds_dock.h"
#include "ui_test_util.h"

using namespace catlas;
using namespace catlas::ui;
using namespace catlas::ui::test;

namespace {

const QString kEdgeSeed = QStringLiteral("{(fA0-P-eB0,1)}");  // sphere on the slab's edge: realisable

GenerationParameters editedParameters(const GenerationParameters& base) {
  GenerationParameters p = base;
  p.angularStep = M_PI / 40;
  p.parametricStep = 1.0 / 60;
  p.faceParametric = {{"fB0", 0.01}};
  p.faceAngular = {{"fA0", 0.05}};
  p.M = 6;
  p.N = 321;
  return p;
}

bool sameParameters(const GenerationParameters& a, const GenerationParameters& b) {
  return a.angularStep == b.angularStep && a.parametricStep == b.parametricStep && a.faceParametric == b.faceParametric &&
         a.faceAngular == b.faceAngular && a.M == b.M && a.N == b.N;
}

double poseDistance(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() + (a.linear() - b.linear()).norm();
}

}  // namespace

class ProjectTests : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void init();
  void cleanup();
  void seedsAndSettingsRoundTripThroughBundle();
  void settingsEditIsUndoable();
  void bundleWithoutSettingsKeepsSceneSeeds();
  void badSettingsAreReportedAndProjectOpens();
  void autosaveFollowsEditsAndRecoversAfterCrash();
  void explicitSaveSupersedesAutosave();
  void cleanCloseDeletesAutosave();
  void unsavedChangesAreOfferedBeforeQuitting();
  void askDialogLaterKeepsAutosave();
  void recoveryChoiceFromCommandLineAndEnvironment();
  void screenshotRunRecoversWithOption();

 private:
  void newWindow();  // a fresh window, as after a restart (the old one is gone without a clean exit)
  void addEdgeSeed();
  std::unique_ptr<MainWindow> window_;
};

void ProjectTests::newWindow() {
  window_.reset();  // no closeEvent: like a crash, the autosave stays (the lock is released)
  window_ = std::make_unique<MainWindow>();
  window_->resize(1200, 800);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  QVERIFY(window_->autosave()->claimed());
  window_->autosave()->setIntervals(60 * 60 * 1000, 20);  // tests wait on the debounce only
  window_->setErrorReporting(MainWindow::ErrorReporting::StandardError);  // a failure must not wait on a dialog
}

void ProjectTests::init() {
  QSettings().remove(QStringLiteral("autosave/lastExplicitSave"));
  newWindow();
  QFile::remove(window_->autosave()->path());
}

void ProjectTests::cleanup() {
  if (window_) QFile::remove(window_->autosave()->path());
  window_.reset();
}

// Shows the graph fixture's edge state and adds it as a seed (the Seeds dock's "Add shown state").
void ProjectTests::addEdgeSeed() {
  const size_t before = window_->seeds().size();
  QTemporaryDir dir;
  QVERIFY(window_->openGraph(copiedGraph(dir)));
  QVERIFY(window_->selectState(1));
  Q_EMIT window_->seedsDock()->addShownStateRequested();
  QCOMPARE(window_->seeds().size(), before + 1);
  QVERIFY(window_->seeds().back().realised.ok);
  QCOMPARE(QString::fromStdString(window_->document()->cfText(window_->seeds().back().seed.cf)), kEdgeSeed);
}

void ProjectTests::seedsAndSettingsRoundTripThroughBundle() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  addEdgeSeed();
  const std::vector<SeedEntry> seeds = window_->seeds();
  const GenerationParameters edited = editedParameters(window_->generationParameters());
  window_->setGenerationParameters(edited, QStringLiteral("Set test steps"));
  QVERIFY(sameParameters(window_->generationParameters(), edited));
  QTemporaryDir dir;
  const QString bundle = dir.filePath(QStringLiteral("p.catlas"));
  QVERIFY2(window_->saveBundle(bundle), qPrintable(window_->lastError()));
  BundleContents contents;
  QString error;
  QVERIFY2(readBundle(bundle, contents, &error), qPrintable(error));
  QCOMPARE(contents.settingsEntry, QStringLiteral("settings.json"));

  QVERIFY(window_->openScene(samplePath(QStringLiteral("cube_on_slab"))));
  QVERIFY2(window_->openScene(bundle), qPrintable(window_->lastError()));
  QCOMPARE(window_->seeds().size(), seeds.size());
  QCOMPARE(window_->seedsDock()->seedCount(), int(seeds.size()));
  for (size_t i = 0; i < seeds.size(); ++i) {
    QVERIFY(window_->seeds()[i].seed.cf == seeds[i].seed.cf);
    QVERIFY(window_->seeds()[i].realised.ok);
    QVERIFY(poseDistance(window_->seeds()[i].realised.pose, seeds[i].realised.pose) < 1e-6);
  }
  QCOMPARE(QString::fromStdString(window_->document()->cfText(window_->seeds()[1].seed.cf)), kEdgeSeed);
  QVERIFY(sameParameters(window_->generationParameters(), edited));
  QVERIFY(!window_->undoStack()->canUndo());  // a freshly opened project has no history
}

void ProjectTests::settingsEditIsUndoable() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  const GenerationParameters original = window_->generationParameters();
  QCOMPARE(original.angularStep, M_PI / 24);  // the scene's (the paper's defaults)
  window_->setGenerationParameters(editedParameters(original), QStringLiteral("Set test steps"));
  QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Set test steps"));
  window_->undoStack()->undo();
  QVERIFY(sameParameters(window_->generationParameters(), original));
  window_->undoStack()->redo();
  QVERIFY(sameParameters(window_->generationParameters(), editedParameters(original)));
}

void ProjectTests::bundleWithoutSettingsKeepsSceneSeeds() {
  QTemporaryDir dir;
  const QString bundle = dir.filePath(QStringLiteral("old.catlas"));
  BundleContents contents;
  QString error;
  const Scene scene = loadSceneFile(samplePath(QStringLiteral("sphere_in_corner")).toStdString());
  const QStringList objects{QString::fromStdString(scene.a.sourceFile), QString::fromStdString(scene.b.sourceFile)};
  QVERIFY2(collectBundle(samplePath(QStringLiteral("sphere_in_corner")), objects, {}, {}, {}, contents, &error), qPrintable(error));
  QVERIFY(writeBundle(bundle, contents, &error));
  QVERIFY2(window_->openScene(bundle), qPrintable(window_->lastError()));
  QCOMPARE(window_->seeds().size(), size_t(1));
  QVERIFY(window_->seeds()[0].realised.ok);
  QCOMPARE(window_->generationParameters().parametricStep, 1.0 / 25);
}

void ProjectTests::badSettingsAreReportedAndProjectOpens() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir dir;
  const QString bundle = dir.filePath(QStringLiteral("bad.catlas"));
  QVERIFY(window_->saveBundle(bundle));
  BundleContents contents;
  QString error;
  QVERIFY(readBundle(bundle, contents, &error));
  contents.files[contents.settingsEntry] = R"({"version": 1, "seeds": [{"cf": "{(fA9-P-fB0,1)}"}]})";
  QVERIFY(writeBundle(bundle, contents, &error));
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(window_->openScene(bundle));  // the project opens with the scene's seeds
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(QStringLiteral("bad.catlas:settings.json")), qPrintable(catcher.text));
  QVERIFY2(catcher.text.contains(QStringLiteral("seed 1")), qPrintable(catcher.text));
  QCOMPARE(window_->seeds().size(), size_t(1));
}

void ProjectTests::autosaveFollowsEditsAndRecoversAfterCrash() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  const QString autosave = window_->autosave()->path();
  QVERIFY(autosave.startsWith(qEnvironmentVariable("XDG_DATA_HOME")));  // AppLocalDataLocation
  QVERIFY(!QFileInfo::exists(autosave));  // nothing edited yet
  QSignalSpy saved(window_->autosave(), &Autosave::saved);
  addEdgeSeed();
  window_->setGenerationParameters(editedParameters(window_->generationParameters()), QStringLiteral("steps"));
  QVERIFY(saved.wait(2000));  // one write after the burst (debounced)
  QTest::qWait(100);
  QCOMPARE(saved.count(), 1);
  BundleContents contents;
  QString error;
  QVERIFY2(readBundle(autosave, contents, &error), qPrintable(error));
  QVERIFY(contents.files.at(contents.settingsEntry).contains(kEdgeSeed.toUtf8()));

  newWindow();  // "crash" and restart
  QVERIFY(window_->autosave()->recoverable(QDateTime()));
  QVERIFY(!window_->offerRecovery(MainWindow::RecoveryChoice::Keep));
  QVERIFY(QFileInfo::exists(autosave));
  QVERIFY(window_->offerRecovery(MainWindow::RecoveryChoice::Recover));
  QVERIFY(window_->isRecoveredProject());
  QVERIFY(window_->windowTitle().contains(QStringLiteral("recovered")));
  QCOMPARE(QString::fromStdString(window_->document()->scene().name), QStringLiteral("sphere on a slab"));
  QCOMPARE(window_->seeds().size(), size_t(2));
  QVERIFY(sameParameters(window_->generationParameters(), editedParameters(GenerationParameters{})));
  QVERIFY(QFileInfo::exists(autosave));  // still unsaved work: recoverable again after another crash

  newWindow();
  QVERIFY(window_->offerRecovery(MainWindow::RecoveryChoice::Discard) == false);
  QVERIFY(!QFileInfo::exists(autosave));
  QVERIFY(!window_->document());
}

void ProjectTests::explicitSaveSupersedesAutosave() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  addEdgeSeed();
  QVERIFY(window_->autosave()->saveNow());
  QTemporaryDir dir;
  QVERIFY(window_->saveBundle(dir.filePath(QStringLiteral("p.catlas"))));
  QVERIFY(!QFileInfo::exists(window_->autosave()->path()));  // the save is the newer state
  QVERIFY(!window_->isRecoveredProject());
  // An autosave older than the last explicit save (e.g. left by a crash before it) is not offered.
  QVERIFY(window_->autosave()->saveNow());
  QSettings().setValue(QStringLiteral("autosave/lastExplicitSave"), QDateTime::currentDateTime().addSecs(60));
  newWindow();
  QVERIFY(!window_->autosave()->recoverable(QSettings().value(QStringLiteral("autosave/lastExplicitSave")).toDateTime()));
  QVERIFY(!window_->offerRecovery(MainWindow::RecoveryChoice::Recover));
  QVERIFY(!window_->document());
}

void ProjectTests::cleanCloseDeletesAutosave() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  addEdgeSeed();
  QVERIFY(window_->autosave()->saveNow());
  QVERIFY(QFileInfo::exists(window_->autosave()->path()));
  MessageBoxCatcher catcher;  // "Save changes?": Discard
  catcher.answer = QMessageBox::Discard;
  catcher.arm();
  QVERIFY(window_->close());
  QVERIFY(catcher.seen);
  QVERIFY(!QFileInfo::exists(window_->autosave()->path()));
}

// Quitting with edits not in a bundle asks Save / Discard / Cancel; Cancel keeps the window, Save writes
// the open bundle first; a project without edits closes without asking.
void ProjectTests::unsavedChangesAreOfferedBeforeQuitting() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(!window_->hasUnsavedChanges());
  addEdgeSeed();
  QVERIFY(window_->hasUnsavedChanges());
  QVERIFY(window_->isWindowModified());
  QVERIFY(window_->windowTitle().contains(QStringLiteral("[*]")));  // Qt's placeholder for the "*"

  MessageBoxCatcher cancel;
  cancel.answer = QMessageBox::Cancel;
  cancel.arm();
  QVERIFY(!window_->close());
  QVERIFY(cancel.seen);
  QVERIFY2(cancel.text.contains(QStringLiteral("not saved")), qPrintable(cancel.text));
  QVERIFY(window_->isVisible());
  QVERIFY(window_->hasUnsavedChanges());

  QTemporaryDir dir;
  const QString bundle = dir.filePath(QStringLiteral("p.catlas"));
  QVERIFY(window_->saveBundle(bundle));
  QVERIFY(!window_->hasUnsavedChanges());
  QCOMPARE(window_->bundlePath(), QFileInfo(bundle).absoluteFilePath());
  const size_t seedsSaved = window_->seeds().size();
  window_->undoStack()->undo();  // removes the edge seed again: an edit the bundle does not hold
  QCOMPARE(window_->seeds().size(), seedsSaved - 1);
  QVERIFY(window_->hasUnsavedChanges());
  MessageBoxCatcher save;
  save.answer = QMessageBox::Save;
  save.arm();
  QVERIFY(window_->close());
  QVERIFY(save.seen);

  newWindow();
  QVERIFY(window_->openBundle(bundle));
  QCOMPARE(window_->seeds().size(), seedsSaved - 1);  // what the window held when it closed
  QVERIFY(!window_->hasUnsavedChanges());  // just opened
  MessageBoxCatcher none;
  none.arm();
  QVERIFY(window_->close());
  QVERIFY(!none.seen);
}

void ProjectTests::askDialogLaterKeepsAutosave() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  addEdgeSeed();
  QVERIFY(window_->autosave()->saveNow());
  newWindow();
  MessageBoxCatcher catcher;  // closes the box without a choice: "Later"
  catcher.arm();
  QVERIFY(!window_->offerRecovery(MainWindow::RecoveryChoice::Ask));
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(QStringLiteral("did not close cleanly")), qPrintable(catcher.text));
  QVERIFY(QFileInfo::exists(window_->autosave()->path()));
}

void ProjectTests::recoveryChoiceFromCommandLineAndEnvironment() {
  using Choice = MainWindow::RecoveryChoice;
  QString error;
  const QString app = QStringLiteral("contact-atlas");
  QCOMPARE(parseGuiOptions({app}, &error)->recovery, Choice::Ask);
  QCOMPARE(parseGuiOptions({app, QStringLiteral("--screenshot"), QStringLiteral("x.png")}, &error)->recovery, Choice::Keep);
  QCOMPARE(parseGuiOptions({app, QStringLiteral("--recover")}, &error)->recovery, Choice::Recover);
  QCOMPARE(parseGuiOptions({app, QStringLiteral("--no-recover")}, &error)->recovery, Choice::Discard);
  QVERIFY(!parseGuiOptions({app, QStringLiteral("--recover"), QStringLiteral("--no-recover")}, &error));
  qputenv("CATLAS_RECOVERY", "discard");
  QCOMPARE(parseGuiOptions({app}, &error)->recovery, Choice::Discard);
  QCOMPARE(parseGuiOptions({app, QStringLiteral("--recover")}, &error)->recovery, Choice::Recover);  // option wins
  qputenv("CATLAS_RECOVERY", "sometimes");
  QVERIFY(!parseGuiOptions({app}, &error));
  QVERIFY(error.contains(QStringLiteral("CATLAS_RECOVERY")));
  qunsetenv("CATLAS_RECOVERY");
}

void ProjectTests::screenshotRunRecoversWithOption() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  addEdgeSeed();
  QVERIFY(window_->autosave()->saveNow());
  newWindow();
  QTemporaryDir dir;
  QString error;
  auto o = parseGuiOptions({QStringLiteral("contact-atlas"), samplePath(QStringLiteral("cube_on_slab")),
                            QStringLiteral("--screenshot"), dir.filePath(QStringLiteral("r.png"))}, &error);
  QVERIFY(o);
  QCOMPARE(applyGuiOptions(*window_, *o), 0);  // batch, no choice: the autosave is kept, SCENE opened
  QCOMPARE(QString::fromStdString(window_->document()->scene().name), QStringLiteral("cube on a slab"));
  QVERIFY(QFileInfo::exists(window_->autosave()->path()));
  newWindow();
  o->recovery = MainWindow::RecoveryChoice::Recover;
  QCOMPARE(applyGuiOptions(*window_, *o), 0);
  QCOMPARE(QString::fromStdString(window_->document()->scene().name), QStringLiteral("sphere on a slab"));
  QCOMPARE(window_->seeds().size(), size_t(2));
  QVERIFY(!QImage(dir.filePath(QStringLiteral("r.png"))).isNull());
}

int runProjectTests(int argc, char** argv) {
  ProjectTests tests;
  return QTest::qExec(&tests, argc, argv);
}

#include "test_project.moc"
