// GUI tests of the tools that work on the shown state: File > Export > State as glTF / OBJ, and the
// Step size dock (Sec. 4.6: measure, table, proposal, Apply as an undoable settings edit), and seed
// picking by hand: moving A with Ctrl+drag (free, or keeping the shown contacts) and snapping picked
// elements into contact.
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <memory>

#include "contact/contact_formation.h"
#include "gui_session.h"
#include "pose_drag.h"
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
  void dragMathFollowsTheCamera();
  void ctrlDragMovesAFreelyOrKeepingContacts();
  void snapPutsPickedElementsIntoContact();
  void importsAMeshAsAnObjectFile();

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

void StateToolsTests::dragMathFollowsTheCamera() {
  const DragFrame frame{Vec3::UnitX(), Vec3::UnitZ(), Vec3::UnitY(), 0.01};
  const Pose start = poseFromVector({1, 2, 3, 0, 0, 0});
  const Pose moved = translatedByDrag(start, frame, 10, 20);  // right 10 px, down 20 px
  QVERIFY((moved.translation() - Vec3(1.1, 2, 2.8)).norm() < 1e-12);
  QVERIFY((pushedAlongView(start, frame, 2, 0.5).translation() - Vec3(1, 3, 3)).norm() < 1e-12);
  const Vec3 pivot(1, 2, 4);
  const Pose turned = rotatedByDrag(start, pivot, frame, 180, 0);  // 90 degrees about the view's up (z)
  QVERIFY(std::abs((turned.translation() - pivot).norm() - (start.translation() - pivot).norm()) < 1e-12);
  QVERIFY((turned.linear() * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-9);
}

namespace {
// A Ctrl+left drag in the 3D view, as the mouse makes it.
void ctrlDrag(QWidget* view, QPoint from, QPoint to, Qt::KeyboardModifiers extra = {}) {
  const Qt::KeyboardModifiers mods = Qt::ControlModifier | extra;
  QTest::mousePress(view, Qt::LeftButton, mods, from);
  for (int k = 1; k <= 4; ++k) {
    const QPointF at = QPointF(from) + (QPointF(to - from) * k) / 4.0;
    QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, mods);
    QApplication::sendEvent(view, &move);
  }
  QTest::mouseRelease(view, Qt::LeftButton, mods, to);
}
}  // namespace

void StateToolsTests::ctrlDragMovesAFreelyOrKeepingContacts() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(window_->showSeed(0));  // the sphere resting on the slab: {(fA0-P-fB0,1)}
  StateView3D* view = window_->stateView();
  const ContactFormation resting = view->currentAnalysis().cf;
  QCOMPARE(view->currentCfText(), QStringLiteral("{(fA0-P-fB0,1)}"));
  const Pose before = view->currentPose();
  const QPoint c = view->rect().center();

  window_->setKeepContactsWhileMoving(false);
  ctrlDrag(view, c, c + QPoint(0, -60));  // up the screen: the sphere lifts off the slab
  QVERIFY((view->currentPose().translation() - before.translation()).norm() > 1e-3);
  QVERIFY(view->currentPose().translation().z() > before.translation().z());
  QCOMPARE(view->currentCfText(), QStringLiteral("{}"));
  QVERIFY(window_->liveCfText().contains(QStringLiteral("{}")));

  QVERIFY(window_->showSeed(0));
  window_->setKeepContactsWhileMoving(true);
  ctrlDrag(view, c, c + QPoint(70, -60));  // the same lift, with contacts kept: the sphere slides instead
  const Pose slid = view->currentPose();
  QVERIFY((slid.translation() - before.translation()).norm() > 1e-3);
  QVERIFY(std::abs(slid.translation().z() - before.translation().z()) < 1e-3);
  QVERIFY(view->currentAnalysis().cf == resting);
  QVERIFY(!view->currentAnalysis().penetration);
  QVERIFY(window_->liveCfText().contains(QStringLiteral("fA0-P-fB0")));
  ctrlDrag(view, c, c + QPoint(40, 0), Qt::ShiftModifier);  // Ctrl+Shift: turn it, still resting
  QVERIFY((view->currentPose().linear() - slid.linear()).norm() > 1e-3);
  QVERIFY(view->currentAnalysis().cf == resting);
  window_->setKeepContactsWhileMoving(false);
}

void StateToolsTests::snapPutsPickedElementsIntoContact() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(window_->showSeed(0));
  StateView3D* view = window_->stateView();
  QVERIFY(window_->moveAByHand(poseFromVector({0.5, 0.3, 2.5, 0, 0, 0})));  // floating well above the slab
  QCOMPARE(view->currentCfText(), QStringLiteral("{}"));
  MessageBoxCatcher nothingPicked;
  nothingPicked.arm();
  QVERIFY(!window_->snapPickedIntoContact());
  QVERIFY(nothingPicked.seen && nothingPicked.text.contains(QStringLiteral("pick an element")));
  // Click over the view until the sphere and the slab have each been picked, as a user would.
  view->fitView();  // both objects in view
  // The slab's top face (fB0) for B: snapping to one of its bottom edges from above has no answer
  // near the shown pose, and the window then says so in a dialog.
  const Object& slab = window_->document()->b();
  const auto bothPicked = [&] { return view->pickedOnA() && view->pickedOnB() && slab.elementName(*view->pickedOnB()) == "fB0"; };
  for (int y = 10; y < view->height() && !bothPicked(); y += 20)
    for (int x = 10; x < view->width() && !bothPicked(); x += 20) view->pickAt(QPointF(x, y));
  QVERIFY(bothPicked());
  MessageBoxCatcher failure;  // a failed snap reports in a dialog: never wait on it
  failure.arm();
  QVERIFY2(window_->snapPickedIntoContact(), qPrintable(failure.text));
  const Analysis& snapped = view->currentAnalysis();
  QVERIFY(!snapped.penetration);
  QCOMPARE(snapped.cf.card(), 1);
  const PrincipalContact& pc = snapped.cf.entries().front().first;
  QVERIFY(pc.a == *view->pickedOnA());
  QVERIFY(pc.b == *view->pickedOnB());
}

// File > Import mesh as object: the sample cube mesh becomes an object file a scene can name; a file
// that is no mesh gives the dialog naming it, and writes nothing.
void StateToolsTests::importsAMeshAsAnObjectFile() {
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("cube.yaml"));
  QVERIFY2(window_->importMeshAsObject(QStringLiteral(CATLAS_SAMPLES_DIR "/mesh_cube_on_slab/cube.stl"),
                                       out, QStringLiteral("B")),
           qPrintable(window_->lastError()));
  const QByteArray yaml = readFile(out);
  QVERIFY(yaml.contains("fB0"));
  QVERIFY(yaml.contains("fB5"));
  const QString bad = dir.filePath(QStringLiteral("bad.stl"));
  writeFile(bad, "solid nothing\nendsolid\n");
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->importMeshAsObject(bad, dir.filePath(QStringLiteral("bad.yaml")), QStringLiteral("A")));
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(bad), qPrintable(catcher.text));
  QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("bad.yaml"))));
}

int runStateToolsTests(int argc, char** argv) {
  StateToolsTests tests;
  return QTest::qExec(&tests, argc, argv);
}

#include "test_state_tools.moc"
