// GUI tests of the tools that work on the shown state: File > Export > State as glTF / OBJ, and the
// Step size dock (Sec. 4.6: measure, table, proposal, Apply as an undoable settings edit).
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <memory>

#include "gui_session.h"
#include "main_window.h"
#include "state_view_3d.h"
#include "step_size_dock.h"
#include "ui_test_util.h"

using namespace catlas;
using namespace catlas::ui;
using namespace catlas::ui::test;

class StateToolsTests : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void cleanupTestCase();
  void exportsShownStateAsGltfGlbAndObj();
  void badExportNameIsReported();
  void stepSizeDockMeasuresAndAppliesUndoably();
  void stepSizeNeedsAContactState();

 private:
  std::unique_ptr<MainWindow> window_;
};

void StateToolsTests::initTestCase() {
  window_ = std::make_unique<MainWindow>();
  window_->resize(1400, 860);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

void StateToolsTests::cleanupTestCase() { window_.reset(); }

void StateToolsTests::exportsShownStateAsGltfGlbAndObj() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(window_->showSeed(0));
  QTemporaryDir dir;
  const QString gltf = dir.filePath(QStringLiteral("state.gltf")), glb = dir.filePath(QStringLiteral("state.glb")),
                obj = dir.filePath(QStringLiteral("state.obj"));
  for (const QString& f : {gltf, glb, obj}) QVERIFY2(window_->exportStateScene(f), qPrintable(window_->lastError()));
  const QByteArray gltfText = readFile(gltf);  // JSON naming both meshes (core's test re-imports them)
  QVERIFY(gltfText.contains("\"asset\""));
  QVERIFY(gltfText.contains("\"A\"") && gltfText.contains("\"B\""));
  QVERIFY(readFile(glb).startsWith("glTF"));  // binary glTF's magic
  const QByteArray objText = readFile(obj);
  QVERIFY(objText.contains("\no A") || objText.contains("\ng A"));
  QVERIFY(objText.contains("\nv "));
}

void StateToolsTests::badExportNameIsReported() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir dir;
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->exportStateScene(dir.filePath(QStringLiteral("state.stl"))));
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(QStringLiteral(".gltf, .glb or .obj")), qPrintable(catcher.text));
}

void StateToolsTests::stepSizeDockMeasuresAndAppliesUndoably() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(window_->showSeed(0));  // resting on the slab's top at the origin: slides 5 each way to the edges
  StepSizeDock* dock = window_->stepSizeDock();
  QSignalSpy finished(dock, &StepSizeDock::finished);
  QTest::mouseClick(dock->measureButton(), Qt::LeftButton);
  QVERIFY(finished.wait(60000));
  QVERIFY(dock->measurement() && dock->measurement()->ok);
  const StepSizeMeasurement& m = *dock->measurement();
  QVERIFY(std::abs(m.ranges[0].positive - 5) < 0.02 && std::abs(m.ranges[0].negative - 5) < 0.02);
  QCOMPARE(dock->table()->item(0, 0)->text(), QStringLiteral("tx (plane)"));
  QCOMPARE(dock->table()->item(2, 3)->text(), QStringLiteral("constrained / constrained"));
  QVERIFY2(std::abs(dock->table()->item(0, 2)->text().toDouble() - 5) < 0.02, qPrintable(dock->table()->item(0, 2)->text()));
  QVERIFY(dock->table()->item(5, 2)->text().startsWith(QStringLiteral("180.00")));  // spins freely: the bound, pi
  QVERIFY2(dock->proposalText().contains(QStringLiteral("Proposed steps")), qPrintable(dock->proposalText()));
  QVERIFY(dock->applyButton()->isEnabled());
  // For looking at the dock: CATLAS_UI_SCREENSHOT_DIR=/tmp/shots writes the window there.
  if (const QString shots = qEnvironmentVariable("CATLAS_UI_SCREENSHOT_DIR"); !shots.isEmpty())
    QVERIFY(saveWindowScreenshot(*window_, shots + QStringLiteral("/step_size_dock.png")));

  // A proposal below the current steps (as a narrow concave region gives) applied, then undone.
  const GenerationParameters before = window_->generationParameters();
  window_->applyMeasuredSteps(0.05, 0.01);
  QCOMPARE(window_->generationParameters().angularStep, 0.05);
  QCOMPARE(window_->generationParameters().parametricStep, 0.01);
  QVERIFY(window_->undoStack()->undoText().startsWith(QStringLiteral("Apply measured steps")));
  window_->undoStack()->undo();
  QCOMPARE(window_->generationParameters().angularStep, before.angularStep);
  QCOMPARE(window_->generationParameters().parametricStep, before.parametricStep);
  QTest::mouseClick(dock->applyButton(), Qt::LeftButton);  // the measured proposal: the paper's steps here
  QCOMPARE(window_->generationParameters().angularStep, m.proposedAngular);
  QCOMPARE(window_->generationParameters().parametricStep, m.proposedParametric);
  QVERIFY(window_->undoStack()->canUndo());
}

void StateToolsTests::stepSizeNeedsAContactState() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(window_->openGraph(sphereGraphPath()));
  window_->stateView()->showState(poseFromVector({0, 0, 3, 0, 0, 0}), window_->document()->analyseAt(poseFromVector({0, 0, 3, 0, 0, 0})),
                                  QStringLiteral("floating"));
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->measureStepSizes());
  QVERIFY(catcher.seen && catcher.text.contains(QStringLiteral("not a contact state")));
}

int runStateToolsTests(int argc, char** argv) {
  StateToolsTests tests;
  return QTest::qExec(&tests, argc, argv);
}

#include "test_state_tools.moc"
