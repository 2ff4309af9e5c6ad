// GUI tests of contact-atlas (Qt Test, run under xvfb-run): opening every sample, bad input shown in a
// dialog with the window left open, picking, the graph view (Graphviz layout, search, clicks linked to
// the 3D view), background generation with cancel, and the --screenshot path.
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QComboBox>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>
#include <QThread>
#include <QTimer>
#include <QtTest/QSignalSpy>

#include "cf_labels.h"
#include "contact/realise.h"
#include "graph_layout.h"
#include "graph_path.h"
#include "graph_view.h"
#include "generation_runner.h"
#include "gui_session.h"
#include "io/graph_json.h"
#include "io/scene_file.h"
#include "main_window.h"
#include "motion_dock.h"
#include "plan_dock.h"
#include "project_bundle.h"
#include "review_marks.h"
#include "scene_dock.h"
#include "seeds_dock.h"
#include "state_view_3d.h"
#include "ui_resources.h"
#include "ui_test_util.h"

using namespace catlas;
using namespace catlas::ui;
using namespace catlas::ui::test;

namespace {

QStringList faceNames(const Object& o) {
  QStringList names;
  for (const Face& f : o.faces) names << QString::fromStdString(f.name);
  names.sort();
  return names;
}

QStringList sorted(QStringList names) {
  names.sort();
  return names;
}

struct StateSpec {
  QString cf;
  std::array<double, 6> start;
};

// A graph of real states of a scene: each CF realised by core from a start pose (no generator
// involved), arcs in a chain.
std::shared_ptr<ContactGraph> realisedGraph(const SceneDocument& doc, const std::vector<StateSpec>& specs) {
  auto g = std::make_shared<ContactGraph>();
  for (const StateSpec& spec : specs) {
    const ContactFormation cf = parseContactFormation(spec.cf.toStdString(), doc.a(), doc.b());
    const RealiseResult r = realise(doc.model(), cf, poseFromVector(spec.start));
    if (!r.ok) continue;
    GraphState s;
    s.id = int(g->states.size());
    s.cf = cf;
    s.pose = r.pose;
    s.regions = r.analysis.regions;
    s.dof = contactDof(cf, doc.a(), doc.b());
    s.seed = s.id == 0;
    g->states.push_back(s);
    if (s.id > 0) g->arcs.push_back({s.id - 1, s.id, "test", {}, {}});
  }
  return g;
}

bool uniformColour(const QImage& image, const QRect& region) {
  const QRgb first = image.pixel(region.topLeft());
  for (int y = region.top(); y <= region.bottom(); y += 3)
    for (int x = region.left(); x <= region.right(); x += 3)
      if (image.pixel(x, y) != first) return false;
  return true;
}

// Starts a run and cancels it at once; true when it finished (within a minute) with a graph shown.
bool generatedAndCancelled(MainWindow& window) {
  QSignalSpy finished(&window, &MainWindow::generationFinished);
  if (!window.startGeneration()) return false;
  window.cancelGeneration();
  return (finished.count() == 1 || finished.wait(60000)) && window.graph();
}

// The window's action whose text contains `text` (the last such), or null.
QAction* actionContaining(MainWindow& window, const QString& text) {
  QAction* found = nullptr;
  for (QAction* a : window.findChildren<QAction*>())
    if (a->text().contains(text)) found = a;
  return found;
}

}  // namespace

class MainWindowTests : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void cleanupTestCase();
  void opensEverySample_data();
  void opensEverySample();
  void badObjectFileShowsDialogAndWindowStays_data();
  void badObjectFileShowsDialogAndWindowStays();
  void seedSelectionUpdates3DView();
  void pickingNamesAnElement();
  void orbitZoomAndFitChangeThe3DView();
  void commandLineIsParsed();
  void graphvizLaysOutWithEveryEngine();
  void graphSearchHighlightsMatchingStates();
  void largeGraphIsLaidOutWithSfdpAndSaysSo();
  void clickingGraphNodeShowsStateIn3DView();
  void generationRunsOnWorkerAndCancels();
  void completedGenerationRecordsItsSampling();
  void continueGoesOnWithACancelledRun();
  void continueDroppingStaleGoesOnWhereContinueRefuses();
  void severalPcChangeSettingIsUndoableAndRecorded();
  void metContactsSettingIsUndoableSavedAndRecorded();
  void screenshotWritesNonUniformPng();
  void openGraphFileShowsItsStates();
  void badGraphFileShowsDialogAndKeepsGraph_data();
  void badGraphFileShowsDialogAndKeepsGraph();
  void commandLineOpensGraph();
  void clickingArcPlaysItsMotion();
  void motionScrubsAndPauses();
  void shortestPathIsBreadthFirstOverUndirectedArcs();
  void planningHighlightsPathAndPlaysIt();
  void nodeContextMenuSetsPlanStart();
  void reviewMarksRoundTripThroughSidecar();
  void handCheckMarksColourCountFilterAndPersist();
  void unreadableSidecarIsReportedAndNotOverwritten();
  void undoRedoSeedEdits();
  void findSeedsAddsSettledSeedsAsOneUndoStep();
  void undoRedoReviewMarks();
  void exportsGraphViewAsSvgAndPng();
  void exportsGraphAsJsonGraphMLAndDot();
  void bundleSavesAndReopensProject();
  void hostileBundleIsRefused_data();
  void hostileBundleIsRefused();

 private:
  // Starts a run and cancels it at its first snapshot (after the seed's node); true once it finished.
  bool generateAndCancelAtFirstSnapshot(QSignalSpy& finished);
  std::unique_ptr<MainWindow> window_;
};

void MainWindowTests::initTestCase() {
  // Qt's offscreen platform (used when xvfb-run is missing) has no OpenGL: QOpenGLWidget cannot run.
  QOpenGLContext probe;
  if (!probe.create()) QSKIP("no OpenGL on this platform: the GUI tests need an X server (install xvfb)");
  window_ = std::make_unique<MainWindow>();
  window_->resize(1400, 860);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

void MainWindowTests::cleanupTestCase() {
  // Tests mark copies of the fixture graph: a sidecar beside the fixture would leak into later runs.
  QVERIFY(!QFileInfo::exists(reviewSidecarPath(sphereGraphPath())));
  window_.reset();
}

void MainWindowTests::opensEverySample_data() {
  QTest::addColumn<QString>("sample");
  for (const char* s : {"example1", "example2", "example3", "sphere_on_slab", "cube_on_slab", "cylinder_on_slab",
                        "sphere_in_corner"})
    QTest::newRow(s) << QString::fromLatin1(s);
}

void MainWindowTests::opensEverySample() {
  QFETCH(QString, sample);
  QVERIFY2(window_->openScene(samplePath(sample)), qPrintable(window_->lastError()));
  const Scene reference = loadSceneFile(samplePath(sample).toStdString());
  QCOMPARE(sorted(window_->sceneDock()->listedElements(true, ElementKind::Face)), faceNames(reference.a));
  QCOMPARE(sorted(window_->sceneDock()->listedElements(false, ElementKind::Face)), faceNames(reference.b));
  QCOMPARE(window_->sceneDock()->listedElements(false, ElementKind::Edge).size(), int(reference.b.edges.size()));
  QCOMPARE(window_->seedsDock()->seedCount(), int(reference.seeds.size()));
  QVERIFY(window_->windowTitle().contains(QString::fromStdString(reference.name)));
  QVERIFY(window_->stateView()->graphicsError().isEmpty());
  if (sample == QLatin1String("example1")) {
    QCOMPARE(window_->sceneDock()->listedElements(true, ElementKind::Face), (QStringList{"fA0", "fA1"}));
    QCOMPARE(window_->sceneDock()->listedElements(false, ElementKind::Face), (QStringList{"fB0", "fB1", "fB2"}));
  }
}

void MainWindowTests::badObjectFileShowsDialogAndWindowStays_data() {
  QTest::addColumn<QString>("objectFile");
  QTest::addColumn<QString>("expected");
  QTest::newRow("syntax") << QStringLiteral("bad_syntax.yaml") << QStringLiteral("bad_syntax.yaml:");
  QTest::newRow("unknown variable") << QStringLiteral("bad_unknown_variable.yaml") << QStringLiteral("bad_unknown_variable.yaml:");
  QTest::newRow("division by zero") << QStringLiteral("bad_division_by_zero.yaml") << QStringLiteral("bad_division_by_zero.yaml");
  QTest::newRow("missing object") << QString() << QStringLiteral("no_such_object.yaml");
}

void MainWindowTests::badObjectFileShowsDialogAndWindowStays() {
  QFETCH(QString, objectFile);
  QFETCH(QString, expected);
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir dir;
  QString scene = fixturePath(QStringLiteral("bad_scene_missing_object.yaml"));
  if (!objectFile.isEmpty()) {
    scene = dir.filePath(QStringLiteral("scene.yaml"));
    QFile f(scene);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QStringLiteral("name: bad\nA: %1\nB: %2\n").arg(fixturePath(objectFile), fixturePath(QStringLiteral("sphere.yaml"))).toUtf8());
  }
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->openScene(scene));
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(expected), qPrintable(catcher.text));
  QVERIFY(window_->isVisible());
  QVERIFY(window_->document());  // the previous scene stays open
  QCOMPARE(QString::fromStdString(window_->document()->scene().name), QStringLiteral("sphere on a slab"));
}

void MainWindowTests::seedSelectionUpdates3DView() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_in_corner"))));
  QVERIFY(window_->showSeed(0));
  QCOMPARE(window_->stateView()->currentCfText(), QStringLiteral("{(fA0-P-fB0,1),(fA0-P-fB1,1),(fA0-P-fB2,1)}"));
  QVERIFY(window_->liveCfText().contains(window_->stateView()->currentCfText()));
  QCOMPARE(window_->stateView()->currentAnalysis().regions.size(), size_t(3));
}

void MainWindowTests::pickingNamesAnElement() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  StateView3D* view = window_->stateView();
  QSignalSpy picked(view, &StateView3D::elementPicked);
  QTest::mouseClick(view, Qt::LeftButton, {}, view->rect().center());
  QCOMPARE(picked.count(), 1);
  const QString description = view->lastPickDescription();
  QVERIFY2(description.startsWith(QStringLiteral("face f")) || description.startsWith(QStringLiteral("edge e")),
           qPrintable(description));
  QVERIFY(description.contains(QStringLiteral(": ")));  // name, then the App. A class
}

void MainWindowTests::orbitZoomAndFitChangeThe3DView() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("cube_on_slab"))));
  StateView3D* view = window_->stateView();
  const QImage fitted = view->grabFramebuffer();
  QVERIFY(!uniformColour(fitted, fitted.rect().adjusted(20, 20, -20, -20)));
  const QPoint c = view->rect().center();
  QTest::mousePress(view, Qt::LeftButton, {}, c);
  QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(80, 30)), view->mapToGlobal(QPointF(c + QPoint(80, 30))),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  QTest::mouseRelease(view, Qt::LeftButton, {}, c + QPoint(80, 30));
  const QImage orbited = view->grabFramebuffer();
  QVERIFY(orbited != fitted);
  QWheelEvent wheel(QPointF(c), view->mapToGlobal(QPointF(c)), {}, QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  QVERIFY(view->grabFramebuffer() != orbited);
  QTest::keyClick(view, Qt::Key_F);  // fit: the framing is back, the orbit stays
  QVERIFY(view->grabFramebuffer() != orbited);
}

void MainWindowTests::commandLineIsParsed() {
  QString error;
  const auto o = parseGuiOptions({QStringLiteral("contact-atlas"), QStringLiteral("scene.yaml"), QStringLiteral("--generate"),
                                  QStringLiteral("--select"), QStringLiteral("3"), QStringLiteral("--neighbours"),
                                  QStringLiteral("--screenshot"), QStringLiteral("out.png")},
                                 &error);
  QVERIFY2(o, qPrintable(error));
  QVERIFY(o->neighbours);
  QCOMPARE(o->scene, QStringLiteral("scene.yaml"));
  QVERIFY(o->generate);
  QCOMPARE(o->select.value_or(-1), 3);
  QCOMPARE(o->screenshot, QStringLiteral("out.png"));
  QVERIFY(!parseGuiOptions({QStringLiteral("contact-atlas"), QStringLiteral("--select"), QStringLiteral("x")}, &error));
  QVERIFY(error.contains(QStringLiteral("--select")));
}

void MainWindowTests::graphvizLaysOutWithEveryEngine() {
  const std::vector<QSizeF> sizes(4, QSizeF(60, 30));
  const std::vector<std::pair<int, int>> arcs{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  for (const QString& engine : layoutEngines()) {
    const GraphLayout layout = layoutGraph(sizes, arcs, engine);
    QVERIFY2(layout.ok, qPrintable(engine + QStringLiteral(": ") + layout.message));
    QCOMPARE(layout.centres.size(), size_t(4));
    QVERIFY(layout.centres[0] != layout.centres[1]);
  }
}

// dot took minutes on Example 3's complete graph (1 817 states) with the GUI frozen: above
// kDotMaxStates states or kDotMaxArcs arcs a choice of dot is laid out with sfdp, and the view says so.
void MainWindowTests::largeGraphIsLaidOutWithSfdpAndSaysSo() {
  QCOMPARE(engineForSize(QStringLiteral("dot"), kDotMaxStates, kDotMaxArcs), QStringLiteral("dot"));
  QCOMPARE(engineForSize(QStringLiteral("dot"), kDotMaxStates + 1, 0), QStringLiteral("sfdp"));
  QCOMPARE(engineForSize(QStringLiteral("dot"), 10, kDotMaxArcs + 1), QStringLiteral("sfdp"));
  QCOMPARE(engineForSize(QStringLiteral("neato"), 5000, 20000), QStringLiteral("neato"));
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_in_corner"))));
  auto graph = realisedGraph(*window_->document(), {{QStringLiteral("{(fA0-P-fB0,1)}"), {1, 1.5, 1.5, 0, 0, 0}}});
  QCOMPARE(graph->states.size(), size_t(1));
  // A chain of copies of the one state, with chords: the view lays out ids and arcs, not poses.
  const int n = int(kDotMaxStates) + 50;
  while (int(graph->states.size()) < n) {
    GraphState s = graph->states.front();
    s.id = int(graph->states.size());
    s.seed = false;
    graph->states.push_back(s);
    graph->arcs.push_back({s.id - 1, s.id, "test", {}, {}});
    if (s.id >= 7) graph->arcs.push_back({s.id - 7, s.id, "test", {}, {}});
  }
  QElapsedTimer clock;
  clock.start();
  window_->graphView()->setLayoutEngine(QStringLiteral("dot"));
  window_->showGraph(graph);
  GraphView* view = window_->graphView();
  QCOMPARE(view->nodeCount(), n);
  QVERIFY2(view->layoutMessage().contains(QStringLiteral("sfdp")), qPrintable(view->layoutMessage()));
  qInfo() << n << "states laid out and drawn in" << clock.elapsed() << "ms";
}

void MainWindowTests::graphSearchHighlightsMatchingStates() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_in_corner"))));
  const auto graph = realisedGraph(*window_->document(),
                                   {{QStringLiteral("{(fA0-P-fB0,1)}"), {1, 1.5, 1.5, 0, 0, 0}},
                                    {QStringLiteral("{(fA0-P-fB0,1),(fA0-P-fB1,1)}"), {1, 1, 1.5, 0, 0, 0}},
                                    {QStringLiteral("{(fA0-P-fB0,1),(fA0-P-fB1,1),(fA0-P-fB2,1)}"), {1, 1, 1, 0, 0, 0}}});
  QCOMPARE(graph->states.size(), size_t(3));
  window_->showGraph(graph);
  GraphView* view = window_->graphView();
  QCOMPARE(view->nodeCount(), 3);
  QVERIFY(view->layoutMessage().isEmpty());
  view->setSearchText(QStringLiteral("fB1"));
  QCOMPARE(view->matchingStates(), (std::vector<int>{1, 2}));
  view->setSearchText(QStringLiteral("fB2"));
  QCOMPARE(view->matchingStates(), (std::vector<int>{2}));
  view->setSearchText(QString());
  QVERIFY(view->matchingStates().empty());
}

void MainWindowTests::clickingGraphNodeShowsStateIn3DView() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_in_corner"))));
  const auto graph = realisedGraph(*window_->document(),
                                   {{QStringLiteral("{(fA0-P-fB0,1)}"), {1, 1.5, 1.5, 0, 0, 0}},
                                    {QStringLiteral("{(fA0-P-fB0,1),(fA0-P-fB2,1)}"), {1, 1.5, 1, 0, 0, 0}}});
  QCOMPARE(graph->states.size(), size_t(2));
  window_->showGraph(graph);
  GraphView* view = window_->graphView();
  QSignalSpy selected(view, &GraphView::stateSelected);
  const QPoint at = view->nodeViewportPosition(1);
  QVERIFY(at.x() >= 0);
  QTest::mouseClick(view->canvas()->viewport(), Qt::LeftButton, {}, at);
  QCOMPARE(selected.count(), 1);
  QCOMPARE(selected.front().front().toInt(), 1);
  QCOMPARE(window_->stateView()->currentCfText(), QStringLiteral("{(fA0-P-fB0,1),(fA0-P-fB2,1)}"));
  QCOMPARE(window_->stateDock()->shownTitle(), QStringLiteral("state 1"));
}

void MainWindowTests::generationRunsOnWorkerAndCancels() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QSignalSpy finished(window_.get(), &MainWindow::generationFinished);
  int snapshotsOnGuiThread = 0, snapshotsElsewhere = 0;
  const auto counter = connect(window_->generationRunner(), &GenerationRunner::progressed, this, [&](const GraphSnapshot& s) {
    (QThread::currentThread() == qApp->thread() ? snapshotsOnGuiThread : snapshotsElsewhere) += 1;
    QVERIFY(s.graph);
  });
  QVERIFY(window_->startGeneration());
  QVERIFY(window_->isGenerating());
  QVERIFY(!window_->startGeneration());  // one run at a time
  // Cancel midway (a fast generator may already be done: then the graph is complete).
  if (!finished.wait(1500)) window_->cancelGeneration();
  QVERIFY(finished.count() == 1 || finished.wait(30000));
  disconnect(counter);
  QCOMPARE(snapshotsElsewhere, 0);
  const auto graph = window_->graph();
  QVERIFY(graph);
  QVERIFY(!graph->states.empty());
  for (const GraphArc& a : graph->arcs) {
    QVERIFY(a.from >= 0 && a.from < int(graph->states.size()));
    QVERIFY(a.to >= 0 && a.to < int(graph->states.size()));
  }
  QCOMPARE(window_->windowTitle().contains(QStringLiteral("partial")), graph->partial);
  QCOMPARE(window_->graphView()->nodeCount(), int(graph->states.size()));
  const GraphState& last = graph->states.back();
  QVERIFY(window_->selectState(last.id));
  QCOMPARE(window_->stateView()->currentCfText(),
           canonicalCfText(last.cf, window_->document()->a(), window_->document()->b()));
}

// Graph > Generate and complete: the run's graph records the completion's sample count (the setting
// the CLI's --complete gives), and the plain Generate's does not.
void MainWindowTests::completedGenerationRecordsItsSampling() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  for (const int samples : {40, 0}) {
    QSignalSpy finished(window_.get(), &MainWindow::generationFinished);
    QVERIFY(window_->startGeneration(samples));
    window_->cancelGeneration();
    QVERIFY(finished.count() == 1 || finished.wait(30000));
    const auto graph = window_->graph();
    QVERIFY(graph);
    QCOMPARE(graph->parameters.completionSamples, samples);
    QVERIFY(!graph->states.empty());
  }
}

bool MainWindowTests::generateAndCancelAtFirstSnapshot(QSignalSpy& finished) {
  const int before = int(finished.count());
  const auto firstSnapshot = connect(window_->generationRunner(), &GenerationRunner::progressed, this,
                                     [this](const GraphSnapshot&) { window_->cancelGeneration(); });
  const bool done = window_->startGeneration() && (finished.count() > before || finished.wait(60000));
  disconnect(firstSnapshot);
  return done;
}

// Graph > Continue generation: a run cancelled after its first node goes on from that graph (its
// states kept as they were, in order) to more; the graph notes the resumption.
void MainWindowTests::continueGoesOnWithACancelledRun() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  window_->setErrorReporting(MainWindow::ErrorReporting::StandardError);  // the refusal must not wait on a dialog
  QVERIFY(!window_->continueGeneration());  // nothing to continue yet
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
  QSignalSpy finished(window_.get(), &MainWindow::generationFinished);
  QVERIFY(generateAndCancelAtFirstSnapshot(finished));
  const auto partial = window_->graph();
  QVERIFY(partial && partial->partial);
  QVERIFY(window_->continueGeneration());
  QVERIFY(window_->isGenerating());
  QVERIFY(!window_->continueGeneration());  // one run at a time
  QVERIFY(finished.count() == 2 || finished.wait(120000));
  const auto resumed = window_->graph();
  QVERIFY(resumed);
  QVERIFY(resumed->states.size() > partial->states.size());
  for (size_t i = 0; i < partial->states.size(); ++i) {
    QVERIFY(resumed->states[i].cf == partial->states[i].cf);
    QVERIFY(resumed->states[i].pose.isApprox(partial->states[i].pose, 0));
  }
  bool noted = false;
  for (const std::string& n : resumed->notes) noted |= n.rfind("resumed with", 0) == 0;
  QVERIFY(noted);
}

// A partial graph one of whose states this build no longer confirms (here lifted off its contact,
// as an older build's reading within the tolerance would leave it): Continue refuses it, naming the
// state and the menu entry that goes on; Continue, dropping stale states, drops it and goes on.
void MainWindowTests::continueDroppingStaleGoesOnWhereContinueRefuses() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  window_->setErrorReporting(MainWindow::ErrorReporting::StandardError);
  QSignalSpy finished(window_.get(), &MainWindow::generationFinished);
  QVERIFY(generateAndCancelAtFirstSnapshot(finished));
  QVERIFY(window_->graph() && window_->graph()->partial && window_->graph()->states.size() >= 2);
  auto stale = std::make_shared<ContactGraph>(*window_->graph());
  stale->states[1].pose.translation().z() += 0.1;
  window_->showGraph(stale);
  QVERIFY(window_->continueGeneration());
  QVERIFY(finished.count() == 2 || finished.wait(60000));
  QVERIFY2(window_->lastError().contains(QStringLiteral("state 1 ")), qPrintable(window_->lastError()));
  QVERIFY2(window_->lastError().contains(QStringLiteral("Graph > Continue, dropping stale states")), qPrintable(window_->lastError()));
  QCOMPARE(window_->graph().get(), stale.get());  // the refused graph stays shown
  const auto secondSnapshot = connect(window_->generationRunner(), &GenerationRunner::progressed, this,
                                      [&](const GraphSnapshot&) { window_->cancelGeneration(); });
  QVERIFY(window_->continueGeneration(true));
  QVERIFY(finished.count() == 3 || finished.wait(120000));
  disconnect(secondSnapshot);
  const auto resumed = window_->graph();
  QVERIFY(resumed && resumed.get() != stale.get());
  bool noted = false;
  for (const std::string& n : resumed->notes) noted |= n.rfind("resume dropped state 1 ", 0) == 0;
  QVERIFY(noted);
  QVERIFY(resumed->findState(stale->states[1].cf) >= 0);  // found again from the node that reached it
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
}

// Graph > Search finite motions for several-PC changes: an undoable setting the next run records.
void MainWindowTests::severalPcChangeSettingIsUndoableAndRecorded() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QAction* action = actionContaining(*window_, QStringLiteral("several-PC"));
  QVERIFY(action);
  QVERIFY(!action->isChecked());
  action->trigger();
  QVERIFY(window_->generationParameters().multiChangeMotions);
  window_->undoStack()->undo();
  QVERIFY(!window_->generationParameters().multiChangeMotions);
  QVERIFY(!action->isChecked());
  action->trigger();
  QVERIFY(generatedAndCancelled(*window_));
  QVERIFY(window_->graph()->parameters.multiChangeMotions);
}

// Graph > Add the contacts motions run into as states: undoable, saved with the project, recorded.
void MainWindowTests::metContactsSettingIsUndoableSavedAndRecorded() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QAction* action = actionContaining(*window_, QStringLiteral("contacts motions run into"));
  QVERIFY(action);
  QVERIFY(!action->isChecked());
  action->trigger();
  QVERIFY(window_->generationParameters().metContacts);
  window_->undoStack()->undo();
  QVERIFY(!window_->generationParameters().metContacts);
  QVERIFY(!action->isChecked());
  window_->undoStack()->redo();
  QVERIFY(action->isChecked());
  QTemporaryDir dir;
  const QString bundle = dir.filePath(QStringLiteral("met.catlas"));
  window_->setErrorReporting(MainWindow::ErrorReporting::StandardError);  // a failure must not wait on a dialog
  const bool saved = window_->saveBundle(bundle);
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
  QVERIFY2(saved, qPrintable(window_->lastError()));
  QVERIFY(window_->openScene(samplePath(QStringLiteral("cube_on_slab"))));
  QVERIFY(!window_->generationParameters().metContacts);
  QVERIFY2(window_->openScene(bundle), qPrintable(window_->lastError()));
  QVERIFY(window_->generationParameters().metContacts);
  QVERIFY(action->isChecked());
  QVERIFY(generatedAndCancelled(*window_));
  QVERIFY(window_->graph()->parameters.metContacts);
}

void MainWindowTests::screenshotWritesNonUniformPng() {
  QTemporaryDir dir;
  GuiOptions options;
  options.scene = samplePath(QStringLiteral("example3"));
  options.screenshot = dir.filePath(QStringLiteral("shot.png"));
  QCOMPARE(applyGuiOptions(*window_, options), 0);
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
  QVERIFY(QFileInfo(options.screenshot).size() > 0);
  const QImage image(options.screenshot);
  QVERIFY(!image.isNull());
  QCOMPARE(image.size(), window_->size() * window_->devicePixelRatio());
  const StateView3D* view = window_->stateView();
  const QRect viewRect(view->mapTo(window_.get(), QPoint(0, 0)), view->size());
  const QRect centreLeft(viewRect.center() - QPoint(viewRect.width() / 4, viewRect.height() / 4),
                         QSize(viewRect.width() / 2, viewRect.height() / 2));
  QVERIFY(!uniformColour(image, centreLeft));
}

void MainWindowTests::openGraphFileShowsItsStates() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  const SceneDocument& doc = *window_->document();
  const ContactGraph reference = loadGraphFile(sphereGraphPath().toStdString(), doc.a(), doc.b());
  QVERIFY(reference.states.size() >= 2);
  QVERIFY2(window_->openGraph(sphereGraphPath()), qPrintable(window_->lastError()));
  QCOMPARE(window_->graph()->states.size(), reference.states.size());
  QCOMPARE(window_->graph()->arcs.size(), reference.arcs.size());
  QCOMPARE(window_->graphView()->nodeCount(), int(reference.states.size()));
  QCOMPARE(window_->graphPath(), QFileInfo(sphereGraphPath()).absoluteFilePath());
  QVERIFY(window_->windowTitle().contains(QStringLiteral("%1 states").arg(reference.states.size())));
  // The first state is shown, and the 3D view's CF is what analyse() finds at its recorded pose.
  QCOMPARE(window_->stateDock()->shownTitle().section(QLatin1Char(' '), 0, 1), QStringLiteral("state 0"));
  QCOMPARE(window_->stateView()->currentCfText(), canonicalCfText(reference.states[0].cf, doc.a(), doc.b()));
}

void MainWindowTests::badGraphFileShowsDialogAndKeepsGraph_data() {
  QTest::addColumn<QByteArray>("content");
  QTest::addColumn<QString>("expected");
  const QByteArray pose = "[1,0,0,0, 0,1,0,0, 0,0,1,1, 0,0,0,1]";
  QTest::newRow("syntax") << QByteArray("{\"states\": [\n{\"id\": 0,,}]}") << QStringLiteral("bad.json:2");
  QTest::newRow("not a graph") << QByteArray("[1, 2]") << QStringLiteral("'states' list");
  QTest::newRow("unknown element") << QByteArray("{\"states\": [{\"id\": 0, \"cf\": \"{(fA7-P-fB0,1)}\", \"pose\": " + pose + "}]}")
                                   << QStringLiteral("state 0");
  QTest::newRow("short pose") << QByteArray("{\"states\": [{\"id\": 0, \"cf\": \"{(fA0-P-fB0,1)}\", \"pose\": [1, 2]}]}")
                              << QStringLiteral("16 numbers");
  QTest::newRow("arc to nowhere")
      << QByteArray("{\"states\": [{\"id\": 0, \"cf\": \"{(fA0-P-fB0,1)}\", \"pose\": " + pose +
                    "}], \"arcs\": [{\"from\": 0, \"to\": 5}]}")
      << QStringLiteral("arc 0");
  QTest::newRow("wrong type") << QByteArray("{\"states\": [{\"id\": \"zero\", \"cf\": \"{(fA0-P-fB0,1)}\"}]}")
                              << QStringLiteral("bad.json");
  QTest::newRow("missing file") << QByteArray() << QStringLiteral("no_such_graph.json");
}

void MainWindowTests::badGraphFileShowsDialogAndKeepsGraph() {
  QFETCH(QByteArray, content);
  QFETCH(QString, expected);
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(window_->openGraph(sphereGraphPath()));
  const int nodes = window_->graphView()->nodeCount();
  QTemporaryDir dir;
  QString path = dir.filePath(QStringLiteral("no_such_graph.json"));
  if (!content.isEmpty()) {
    path = dir.filePath(QStringLiteral("bad.json"));
    writeFile(path, content);
  }
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->openGraph(path));
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(expected), qPrintable(catcher.text));
  QVERIFY2(catcher.text.contains(QFileInfo(path).fileName()), qPrintable(catcher.text));
  QVERIFY(window_->isVisible());
  QCOMPARE(window_->graphView()->nodeCount(), nodes);  // the graph shown before stays
  QCOMPARE(window_->graphPath(), QFileInfo(sphereGraphPath()).absoluteFilePath());
}

void MainWindowTests::commandLineOpensGraph() {
  QString error;
  auto o = parseGuiOptions({QStringLiteral("contact-atlas"), samplePath(QStringLiteral("sphere_on_slab")),
                            QStringLiteral("--graph"), sphereGraphPath()},
                           &error);
  QVERIFY2(o, qPrintable(error));
  QCOMPARE(o->graph, sphereGraphPath());
  QVERIFY(!parseGuiOptions({QStringLiteral("contact-atlas"), QStringLiteral("--graph"), sphereGraphPath()}, &error));
  QVERIFY(error.contains(QStringLiteral("SCENE")));
  QTemporaryDir dir;
  o->screenshot = dir.filePath(QStringLiteral("shot.png"));
  o->select = 1;
  QCOMPARE(applyGuiOptions(*window_, *o), 0);
  QCOMPARE(window_->graphPath(), QFileInfo(sphereGraphPath()).absoluteFilePath());
  QCOMPARE(window_->stateDock()->shownTitle().section(QLatin1Char(' '), 0, 1), QStringLiteral("state 1"));
  QVERIFY(!QImage(o->screenshot).isNull());
  o->graph = dir.filePath(QStringLiteral("missing.json"));
  QCOMPARE(applyGuiOptions(*window_, *o), 2);  // batch mode: reported on stderr, exit code 2
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
}

// Opens sphere_on_slab and its graph fixture; motions then play fast.
static void openSphereGraph(MainWindow& w) {
  QVERIFY(w.openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY2(w.openGraph(sphereGraphPath()), qPrintable(w.lastError()));
  w.motionDock()->setFrameInterval(2);
}

static QString cfAt(const MainWindow& w, const Pose& pose) {
  return canonicalCfText(w.document()->analyseAt(pose).cf, w.document()->a(), w.document()->b());
}

void MainWindowTests::clickingArcPlaysItsMotion() {
  openSphereGraph(*window_);
  const ContactGraph& g = *window_->graph();
  const int arcIndex = 4;  // state 0 (on the face) -> state 5 (on a vertex): 19 recorded poses
  const GraphArc& arc = g.arcs[size_t(arcIndex)];
  QVERIFY(arc.poses.size() > 5);
  GraphView* view = window_->graphView();
  const QColor before = view->arcColour(arcIndex);
  const QPoint at = view->arcViewportPosition(arcIndex);
  QVERIFY(at.x() >= 0);
  MotionDock* motion = window_->motionDock();
  QSignalSpy finished(motion, &MotionDock::finished);
  QSignalSpy arcs(view, &GraphView::arcSelected);
  QTest::mouseClick(view->canvas()->viewport(), Qt::LeftButton, {}, at);
  QCOMPARE(arcs.count(), 1);
  QCOMPARE(arcs.front().front().toInt(), arcIndex);
  QVERIFY(view->arcColour(arcIndex) != before);  // the playing arc is highlighted
  QVERIFY2(motion->title().startsWith(QStringLiteral("arc 4: state 0")), qPrintable(motion->title()));
  QCOMPARE(motion->frameCount(), int(arc.poses.size()));
  QVERIFY(motion->isPlaying());
  QVERIFY(finished.wait(20000));
  QCOMPARE(motion->frame(), int(arc.poses.size()) - 1);
  QVERIFY(window_->stateView()->currentPose().isApprox(arc.poses.back()));
  // The live CF is analyse() at the shown pose: at the motion's end, the arc's target state.
  QVERIFY2(window_->liveCfText().contains(cfAt(*window_, arc.poses.back())), qPrintable(window_->liveCfText()));
  QCOMPARE(cfAt(*window_, arc.poses.back()), canonicalCfText(g.states[size_t(arc.to)].cf, window_->document()->a(),
                                                             window_->document()->b()));
}

void MainWindowTests::motionScrubsAndPauses() {
  openSphereGraph(*window_);
  QVERIFY(window_->playArc(0));
  const GraphArc& arc = window_->graph()->arcs[0];
  MotionDock* motion = window_->motionDock();
  QVERIFY(motion->isPlaying());
  QTest::mouseClick(motion->playButton(), Qt::LeftButton);
  QVERIFY(!motion->isPlaying());
  const int frame = motion->frame();
  QTest::qWait(50);
  QCOMPARE(motion->frame(), frame);  // paused means paused
  motion->slider()->setValue(0);
  QCOMPARE(motion->frame(), 0);
  QVERIFY(window_->stateView()->currentPose().isApprox(arc.poses.front()));
  QVERIFY(window_->liveCfText().contains(cfAt(*window_, arc.poses.front())));
  motion->slider()->setValue(7);
  QVERIFY(window_->stateView()->currentPose().isApprox(arc.poses[7]));
  QVERIFY(window_->liveCfText().contains(cfAt(*window_, arc.poses[7])));
  QVERIFY(window_->stateDock()->shownTitle().contains(QStringLiteral("frame 8 / %1").arg(arc.poses.size())));
  QTest::mouseClick(motion->playButton(), Qt::LeftButton);
  QVERIFY(motion->isPlaying());
  QVERIFY(window_->selectState(2));  // showing a state stops the motion
  QVERIFY(!motion->isPlaying());
}

void MainWindowTests::shortestPathIsBreadthFirstOverUndirectedArcs() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  const ContactGraph g = loadGraphFile(sphereGraphPath().toStdString(), window_->document()->a(), window_->document()->b());
  // Edge state 1 to edge state 3: no arc joins them, the face state 0 does (arcs 0: 0-1 and 2: 0-3).
  const auto path = shortestPath(g, 1, 3);
  QVERIFY(path);
  QCOMPARE(path->states, (std::vector<int>{1, 0, 3}));
  QCOMPARE(path->arcs, (std::vector<int>{0, 2}));
  QCOMPARE(path->reversed, (std::vector<bool>{true, false}));
  const PathMotion m = pathMotion(g, *path);
  QCOMPARE(m.poses.size(), g.arcs[0].poses.size() + g.arcs[2].poses.size() - 1);  // state 0's pose once
  QVERIFY(m.poses.front().isApprox(g.arcs[0].poses.back()));
  QVERIFY(m.poses.back().isApprox(g.arcs[2].poses.back()));
  QCOMPARE(m.arcStarts, (std::vector<int>{0, int(g.arcs[0].poses.size()) - 1}));
  QCOMPARE(shortestPath(g, 4, 4)->arcs.size(), size_t(0));
  QVERIFY(!shortestPath(g, 0, 99));
  ContactGraph split = g;
  split.arcs.clear();
  QVERIFY(!shortestPath(split, 0, 1));
}

void MainWindowTests::planningHighlightsPathAndPlaysIt() {
  openSphereGraph(*window_);
  PlanDock* plan = window_->planDock();
  plan->setStart(1);
  plan->setGoal(3);
  QSignalSpy finished(window_->motionDock(), &MotionDock::finished);
  QTest::mouseClick(plan->findButton(), Qt::LeftButton);
  QCOMPARE(window_->graphView()->pathArcs(), (std::vector<int>{0, 2}));
  QVERIFY2(plan->result().contains(QStringLiteral("1 \u2192 0 \u2192 3")), qPrintable(plan->result()));
  const ContactGraph& g = *window_->graph();
  QCOMPARE(window_->motionDock()->frameCount(), int(g.arcs[0].poses.size() + g.arcs[2].poses.size() - 1));
  QVERIFY(window_->motionDock()->isPlaying());
  QVERIFY(finished.wait(20000));
  QVERIFY(window_->stateView()->currentPose().isApprox(g.arcs[2].poses.back()));
  QVERIFY(window_->motionDock()->frameText().startsWith(QStringLiteral("arc 2: state 0")));
  // A graph without the arcs has no path: said so, nothing highlighted.
  auto split = std::make_shared<ContactGraph>(g);
  split->arcs.clear();
  window_->showGraph(split);
  QVERIFY(!window_->planPath(1, 3));
  QVERIFY(window_->graphView()->pathArcs().empty());
  QVERIFY(window_->planDock()->result().startsWith(QStringLiteral("No path")));
}

void MainWindowTests::nodeContextMenuSetsPlanStart() {
  openSphereGraph(*window_);
  GraphView* view = window_->graphView();
  window_->planDock()->setStart(0);
  bool triggered = false;
  QTimer::singleShot(100, [&] {
    auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    if (!menu) return;
    for (QAction* a : menu->actions())
      if (a->text().startsWith(QStringLiteral("Plan from here"))) {
        a->trigger();
        triggered = true;
      }
    menu->close();
  });
  const QPoint at = view->nodeViewportPosition(6);
  QContextMenuEvent event(QContextMenuEvent::Mouse, at, view->canvas()->viewport()->mapToGlobal(at));
  QApplication::sendEvent(view->canvas()->viewport(), &event);
  QVERIFY(triggered);
  QCOMPARE(window_->planDock()->start(), 6);
}

void MainWindowTests::reviewMarksRoundTripThroughSidecar() {
  QCOMPARE(reviewSidecarPath(QStringLiteral("/d/graph.json")), QStringLiteral("/d/graph.review.json"));
  QCOMPARE(reviewSidecarPath(QStringLiteral("/d/graph")), QStringLiteral("/d/graph.review.json"));
  QTemporaryDir dir;
  const QString sidecar = reviewSidecarPath(dir.filePath(QStringLiteral("g.json")));
  const std::map<int, QString> cfs{{0, QStringLiteral("{(fA0-P-fB0,1)}")}, {1, QStringLiteral("{(fA0-P-eB0,1)}")},
                                   {2, QStringLiteral("{(fA0-P-eB1,1)}")}};
  ReviewMarks marks;
  marks.setMark(0, {ReviewStatus::Confirmed, QStringLiteral("rests on the face"), cfs.at(0)});
  marks.setMark(1, {ReviewStatus::Rejected, QStringLiteral("ünïcode \"quoted\" note"), cfs.at(1)});
  marks.setMark(2, {ReviewStatus::Unreviewed, QString(), cfs.at(2)});  // empty: no entry
  QCOMPARE(marks.all().size(), size_t(2));
  QString error;
  QVERIFY2(saveReviewMarks(marks, sidecar, QStringLiteral("g.json"), &error), qPrintable(error));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("g.review.json")});  // no temporaries
  ReviewMarks read;
  QStringList dropped;
  QVERIFY2(loadReviewMarks(read, sidecar, cfs, &error, &dropped), qPrintable(error));
  QVERIFY(dropped.isEmpty());
  QCOMPARE(read.all(), marks.all());
  // A regenerated graph: state 1 now has another CF and state 0 is gone; both marks are dropped, named.
  QVERIFY(loadReviewMarks(read, sidecar, {{1, QStringLiteral("{(fA0-P-vB0,1)}")}}, &error, &dropped));
  QVERIFY(read.empty());
  QCOMPARE(dropped.size(), 2);
  QVERIFY(dropped.join(QLatin1Char(' ')).contains(QStringLiteral("state 1: marked as {(fA0-P-eB0,1)}")));
  // Malformed files give an error naming the file; a missing one is simply "nothing reviewed yet".
  writeFile(sidecar, "{\"format\": \"contact-atlas-review\", \"marks\": [{\"state\": 0, \"status\": \"maybe\"}]}");
  QVERIFY(!loadReviewMarks(read, sidecar, cfs, &error, &dropped));
  QVERIFY2(error.contains(QStringLiteral("g.review.json")) && error.contains(QStringLiteral("status")), qPrintable(error));
  writeFile(sidecar, "{oops");
  QVERIFY(!loadReviewMarks(read, sidecar, cfs, &error, &dropped));
  QVERIFY(error.contains(QStringLiteral("JSON syntax error")));
  QVERIFY(loadReviewMarks(read, dir.filePath(QStringLiteral("none.review.json")), cfs, &error, &dropped));
  QVERIFY(read.empty());
  QVERIFY(!saveReviewMarks(marks, dir.filePath(QStringLiteral("no/such/dir/x.review.json")), QString(), &error));
  QVERIFY(error.contains(QStringLiteral("cannot write")));
}

// A copy of the graph fixture in dir, so its review sidecar is written there.
void MainWindowTests::handCheckMarksColourCountFilterAndPersist() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir dir;
  const QString graph = copiedGraph(dir);
  QVERIFY(window_->openGraph(graph));
  QCOMPARE(window_->reviewCountsText(), QStringLiteral("0 confirmed, 0 rejected, 9 unreviewed"));
  GraphView* view = window_->graphView();
  const QColor unreviewed = view->nodeFill(2);
  // Through the State dock's controls, as a user does it.
  QVERIFY(window_->selectState(2));
  StateDock* dock = window_->stateDock();
  QVERIFY(dock->reviewApplyButton()->isEnabled());
  dock->reviewStatusBox()->setCurrentText(QStringLiteral("confirmed"));
  dock->reviewNoteEdit()->setText(QStringLiteral("rolls over edge eB1 as expected"));
  QTest::mouseClick(dock->reviewApplyButton(), Qt::LeftButton);
  QCOMPARE(window_->reviewMarks().status(2), ReviewStatus::Confirmed);
  QCOMPARE(window_->reviewMarks().mark(2).note, QStringLiteral("rolls over edge eB1 as expected"));
  QVERIFY(window_->setReviewMark(5, ReviewStatus::Rejected, QStringLiteral("vertex contact looks doubtful")));
  QCOMPARE(window_->reviewCountsText(), QStringLiteral("1 confirmed, 1 rejected, 7 unreviewed"));
  QVERIFY(view->nodeFill(2) != unreviewed);
  QVERIFY(view->nodeFill(5) != unreviewed);
  QVERIFY(view->nodeFill(5) != view->nodeFill(2));
  QCOMPARE(view->nodeFill(0), unreviewed);
  // Filter by status: only those states (and arcs between shown states) remain.
  view->setStatusFilter(ReviewStatus::Confirmed);
  QVERIFY(view->isStateShown(2));
  QVERIFY(!view->isStateShown(0) && !view->isStateShown(5));
  view->setStatusFilter(ReviewStatus::Unreviewed);
  QVERIFY(view->isStateShown(0) && !view->isStateShown(2) && !view->isStateShown(5));
  view->setStatusFilter(std::nullopt);
  for (int id = 0; id < 9; ++id) QVERIFY(view->isStateShown(id));
  // The neighbours filter: the selected state and the states an arc joins it to, in either direction.
  QVERIFY(window_->selectState(2));
  view->setNeighbourFilter(true);
  QVERIFY(view->neighbourFilter() && !view->statusFilter());
  std::set<int> near{2};
  for (const GraphArc& a : window_->graph()->arcs) {
    if (a.from == 2) near.insert(a.to);
    if (a.to == 2) near.insert(a.from);
  }
  QVERIFY(near.size() > 1 && near.size() < 9);
  for (int id = 0; id < 9; ++id) QCOMPARE(view->isStateShown(id), near.count(id) > 0);
  QVERIFY(window_->selectState(0));  // follows the selection
  for (const GraphArc& a : window_->graph()->arcs)
    if (a.from == 0 || a.to == 0) QVERIFY(view->isStateShown(a.from) && view->isStateShown(a.to));
  view->setNeighbourFilter(false);
  for (int id = 0; id < 9; ++id) QVERIFY(view->isStateShown(id));
  // Saved beside the graph at once, and read back when the graph is opened again.
  const QString sidecar = dir.filePath(QStringLiteral("graph.review.json"));
  QVERIFY(QFileInfo::exists(sidecar));
  QVERIFY(readFile(sidecar).contains("vertex contact looks doubtful"));
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QVERIFY(window_->reviewMarks().empty());
  QVERIFY(window_->openGraph(graph));
  QCOMPARE(window_->reviewMarks().status(2), ReviewStatus::Confirmed);
  QCOMPARE(window_->reviewMarks().status(5), ReviewStatus::Rejected);
  QCOMPARE(window_->reviewCountsText(), QStringLiteral("1 confirmed, 1 rejected, 7 unreviewed"));
  QVERIFY(window_->selectState(5));
  QCOMPARE(dock->reviewStatusBox()->currentText(), QStringLiteral("rejected"));
  QCOMPARE(dock->reviewNoteEdit()->text(), QStringLiteral("vertex contact looks doubtful"));
  // Back to unreviewed without a note: the mark disappears from the file.
  QVERIFY(window_->setReviewMark(5, ReviewStatus::Unreviewed, QString()));
  QVERIFY(!readFile(sidecar).contains("doubtful"));
  // A seed or a motion frame is not a graph state: nothing to mark.
  QVERIFY(window_->showSeed(0));
  QVERIFY(!dock->reviewApplyButton()->isEnabled());
}

void MainWindowTests::unreadableSidecarIsReportedAndNotOverwritten() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir dir;
  const QString graph = copiedGraph(dir);
  const QString sidecar = dir.filePath(QStringLiteral("graph.review.json"));
  writeFile(sidecar, "{ not json");
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(window_->openGraph(graph));  // the graph opens; only its marks could not be read
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(QStringLiteral("graph.review.json")), qPrintable(catcher.text));
  QVERIFY(window_->setReviewMark(1, ReviewStatus::Confirmed, QString()));
  QCOMPARE(readFile(sidecar), QByteArray("{ not json"));
}

// Ctrl+Z / Ctrl+Shift+Z as the keyboard sends them to the active window.
static void pressUndo(QWidget* w, bool redo = false) {
  QTest::keyClick(w, Qt::Key_Z, redo ? Qt::ControlModifier | Qt::ShiftModifier : Qt::ControlModifier);
}

void MainWindowTests::undoRedoSeedEdits() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  SeedsDock* dock = window_->seedsDock();
  QCOMPARE(window_->seeds().size(), size_t(1));
  const QString original = window_->document()->cfText(window_->seeds()[0].seed.cf).c_str();
  QVERIFY(window_->openGraph(sphereGraphPath()));  // show an edge state, and add it as a seed
  QVERIFY(window_->selectState(1));
  QTest::mouseClick(buttonNamed(dock, QStringLiteral("Add shown state")), Qt::LeftButton);
  QCOMPARE(dock->seedCount(), 2);
  const QString added = window_->document()->cfText(window_->seeds()[1].seed.cf).c_str();
  QCOMPARE(added, QStringLiteral("{(fA0-P-eB0,1)}"));
  dock->setCurrentSeed(0);
  QTest::mouseClick(buttonNamed(dock, QStringLiteral("Remove")), Qt::LeftButton);
  QCOMPARE(dock->seedCount(), 1);
  QCOMPARE(QString(window_->document()->cfText(window_->seeds()[0].seed.cf).c_str()), added);
  pressUndo(window_.get());  // the removed seed is back, in its place
  QCOMPARE(dock->seedCount(), 2);
  QCOMPARE(QString(window_->document()->cfText(window_->seeds()[0].seed.cf).c_str()), original);
  QVERIFY(window_->seeds()[0].realised.ok);
  pressUndo(window_.get());  // the added seed goes
  QCOMPARE(dock->seedCount(), 1);
  QCOMPARE(QString(window_->document()->cfText(window_->seeds()[0].seed.cf).c_str()), original);
  pressUndo(window_.get(), true);
  QCOMPARE(dock->seedCount(), 2);
  QCOMPARE(QString(window_->document()->cfText(window_->seeds()[1].seed.cf).c_str()), added);
  QVERIFY(window_->undoStack()->canRedo());
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));  // another document: no history
  QVERIFY(!window_->undoStack()->canUndo() && !window_->undoStack()->canRedo());
}

// Seeds > Find seeds: a worker samples and settles contacts; the sphere in the V-groove settles on
// both walls (the scene's own seed, not added twice) and on the two walls' end edges past the
// groove's end, added at a pose where its CF holds; one undo removes what was found. A project
// keeps found seeds at their poses.
void MainWindowTests::findSeedsAddsSettledSeedsAsOneUndoStep() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_in_vgroove"))));
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  SeedsDock* dock = window_->seedsDock();
  QCOMPARE(dock->seedCount(), 1);
  QTest::mouseClick(buttonNamed(dock, QStringLiteral("Find seeds")), Qt::LeftButton);
  QVERIFY(dock->isFinding());
  QTRY_VERIFY_WITH_TIMEOUT(!dock->isFinding() && dock->seedCount() > 1, 120000);
  QStringList cfs;
  for (const SeedEntry& e : window_->seeds()) {
    cfs << QString::fromStdString(window_->document()->cfText(e.seed.cf));
    QVERIFY(e.realised.ok);
    QCOMPARE(analyse(window_->document()->model(), e.realised.pose).cf, e.seed.cf);
  }
  QCOMPARE(cfs.count(QStringLiteral("{(fA0-P-fB0,1),(fA0-P-fB1,1)}")), 1);
  QVERIFY2(cfs.contains(QStringLiteral("{(fA0-P-eB1,1),(fA0-P-eB4,1)}")), qPrintable(cfs.join(' ')));
  QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Find seeds"));
  const std::vector<SeedEntry> found = window_->seeds();
  pressUndo(window_.get());
  QCOMPARE(dock->seedCount(), 1);
  pressUndo(window_.get(), true);
  QCOMPARE(dock->seedCount(), int(found.size()));
  // Saved in a project and reopened, found seeds are where they were found (not realised anew). The
  // sphere in the corner: a bundle holds its scene's folder, and this scene's files are all there.
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_in_corner"))));
  QTest::mouseClick(buttonNamed(dock, QStringLiteral("Find seeds")), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!dock->isFinding() && dock->seedCount() > 1, 120000);
  const std::vector<SeedEntry> inCorner = window_->seeds();
  window_->setErrorReporting(MainWindow::ErrorReporting::StandardError);  // never wait on a dialog
  QTemporaryDir dir;
  const QString bundle = dir.filePath(QStringLiteral("found.catlas"));
  QVERIFY2(window_->saveBundle(bundle), qPrintable(window_->lastError()));
  QVERIFY2(window_->openScene(bundle), qPrintable(window_->lastError()));
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
  QCOMPARE(window_->seeds().size(), inCorner.size());
  for (size_t i = 1; i < inCorner.size(); ++i) {
    QVERIFY(window_->seeds()[i].seed.sampled);
    QVERIFY(window_->seeds()[i].realised.ok);
    QVERIFY(window_->seeds()[i].realised.pose.isApprox(inCorner[i].realised.pose, 1e-12));  // to the file's digits
  }
}

void MainWindowTests::undoRedoReviewMarks() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir dir;
  const QString graph = copiedGraph(dir);
  const QString sidecar = dir.filePath(QStringLiteral("graph.review.json"));
  QVERIFY(window_->openGraph(graph));
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  const QColor unreviewed = window_->graphView()->nodeFill(3);
  QVERIFY(window_->setReviewMark(3, ReviewStatus::Confirmed, QStringLiteral("first look")));
  QVERIFY(window_->setReviewMark(3, ReviewStatus::Rejected, QStringLiteral("second look")));
  QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Mark state 3 rejected"));
  pressUndo(window_.get());
  QCOMPARE(window_->reviewMarks().status(3), ReviewStatus::Confirmed);
  QCOMPARE(window_->reviewMarks().mark(3).note, QStringLiteral("first look"));
  QVERIFY(readFile(sidecar).contains("first look"));  // undo is saved too
  pressUndo(window_.get());
  QCOMPARE(window_->reviewMarks().status(3), ReviewStatus::Unreviewed);
  QCOMPARE(window_->graphView()->nodeFill(3), unreviewed);
  QCOMPARE(window_->reviewCountsText(), QStringLiteral("0 confirmed, 0 rejected, 9 unreviewed"));
  QVERIFY(!readFile(sidecar).contains("look"));
  pressUndo(window_.get(), true);
  pressUndo(window_.get(), true);
  QCOMPARE(window_->reviewMarks().status(3), ReviewStatus::Rejected);
  QVERIFY(readFile(sidecar).contains("second look"));
  QCOMPARE(window_->reviewCountsText(), QStringLiteral("0 confirmed, 1 rejected, 8 unreviewed"));
}

void MainWindowTests::exportsGraphViewAsSvgAndPng() {
  openSphereGraph(*window_);
  QTemporaryDir dir;
  const QString svg = dir.filePath(QStringLiteral("graph.svg")), png = dir.filePath(QStringLiteral("graph.png"));
  QVERIFY2(window_->exportGraphView(svg), qPrintable(window_->lastError()));
  const QByteArray svgText = readFile(svg);
  QVERIFY(svgText.startsWith("<?xml"));
  QVERIFY(svgText.contains("<svg"));
  QVERIFY(svgText.contains("fA0-P-vB3"));  // node labels are text in the SVG
  QVERIFY(window_->exportGraphView(png));
  const QImage image(png);
  QVERIFY(!image.isNull());
  const QRectF drawn = window_->graphView()->graphicsScene()->sceneRect();
  QCOMPARE(image.size(), (drawn.size() * 2).toSize());
  QVERIFY(!uniformColour(image, image.rect()));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 2);  // no temporaries left
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->exportGraphView(dir.filePath(QStringLiteral("graph.bmp"))));
  QVERIFY(catcher.seen && catcher.text.contains(QStringLiteral(".svg or .png")));
}

void MainWindowTests::exportsGraphAsJsonGraphMLAndDot() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir source;  // a copy: marking must not write a sidecar beside the fixture
  QVERIFY(window_->openGraph(copiedGraph(source)));
  const SceneDocument& doc = *window_->document();
  QTemporaryDir dir;
  const QString json = dir.filePath(QStringLiteral("out.json"));
  QVERIFY(window_->setReviewMark(4, ReviewStatus::Confirmed, QStringLiteral("kept with the export")));
  QVERIFY2(window_->exportGraph(json), qPrintable(window_->lastError()));
  // Read back by core's reader: the same states, CFs, arcs and motions.
  const ContactGraph back = loadGraphFile(json.toStdString(), doc.a(), doc.b());
  const ContactGraph& shown = *window_->graph();
  QCOMPARE(back.states.size(), shown.states.size());
  QCOMPARE(back.arcs.size(), shown.arcs.size());
  for (size_t i = 0; i < back.states.size(); ++i) QVERIFY(back.states[i].cf == shown.states[i].cf);
  QCOMPARE(back.arcs[4].poses.size(), shown.arcs[4].poses.size());
  // The exported JSON is now the graph's file, and the marks went beside it.
  QCOMPARE(window_->graphPath(), QFileInfo(json).absoluteFilePath());
  QVERIFY(readFile(dir.filePath(QStringLiteral("out.review.json"))).contains("kept with the export"));
  QVERIFY(window_->exportGraph(dir.filePath(QStringLiteral("out.graphml"))));
  const QByteArray graphml = readFile(dir.filePath(QStringLiteral("out.graphml")));
  QVERIFY(graphml.contains("<graphml"));
  QCOMPARE(graphml.count("<node "), int(shown.states.size()));
  QCOMPARE(graphml.count("<edge "), int(shown.arcs.size()));
  QVERIFY(window_->exportGraph(dir.filePath(QStringLiteral("out.dot"))));
  const QByteArray dot = readFile(dir.filePath(QStringLiteral("out.dot")));
  QCOMPARE(QString::fromUtf8(dot), QString::fromStdString(graphToDot(shown, doc.a(), doc.b())));
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->exportGraph(dir.filePath(QStringLiteral("no/such/dir/out.json"))));
  QVERIFY(catcher.seen && catcher.text.contains(QStringLiteral("cannot write")));
}

void MainWindowTests::bundleSavesAndReopensProject() {
  QVERIFY(window_->openScene(samplePath(QStringLiteral("sphere_on_slab"))));
  QTemporaryDir source, dir;
  QVERIFY(window_->openGraph(copiedGraph(source)));
  QVERIFY(window_->setReviewMark(3, ReviewStatus::Confirmed, QStringLiteral("bundled")));
  const QString bundle = dir.filePath(QStringLiteral("project.catlas"));
  window_->setErrorReporting(MainWindow::ErrorReporting::StandardError);  // a failure must not wait on a dialog
  const bool saved = window_->saveBundle(bundle);
  window_->setErrorReporting(MainWindow::ErrorReporting::Dialog);
  QVERIFY2(saved, qPrintable(window_->lastError()));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("project.catlas")});
  BundleContents contents;
  QString error;
  QVERIFY2(readBundle(bundle, contents, &error), qPrintable(error));
  QCOMPARE(contents.sceneEntry, QStringLiteral("scene.yaml"));
  for (const char* entry : {"scene.yaml", "sphere.yaml", "slab.yaml", "graph.json", "graph.review.json", "manifest.json"})
    QVERIFY2(contents.files.count(QString::fromLatin1(entry)), entry);
  QVERIFY(window_->openScene(samplePath(QStringLiteral("cube_on_slab"))));
  QVERIFY2(window_->openScene(bundle), qPrintable(window_->lastError()));  // a .catlas opens as a project
  QCOMPARE(QString::fromStdString(window_->document()->scene().name), QStringLiteral("sphere on a slab"));
  QCOMPARE(window_->graph()->states.size(), size_t(9));
  QCOMPARE(window_->graph()->arcs.size(), size_t(16));
  QCOMPARE(window_->graph()->arcs[4].poses.size(), size_t(19));
  QCOMPARE(window_->reviewMarks().status(3), ReviewStatus::Confirmed);
  QCOMPARE(window_->reviewMarks().mark(3).note, QStringLiteral("bundled"));
  QCOMPARE(window_->seedsDock()->seedCount(), 1);
}

void MainWindowTests::hostileBundleIsRefused_data() {
  QTest::addColumn<QString>("entry");
  QTest::addColumn<QString>("expected");
  QTest::newRow("parent") << QStringLiteral("../evil.yaml") << QStringLiteral("'../' leaves the bundle");
  QTest::newRow("nested parent") << QStringLiteral("objects/../../evil.yaml") << QStringLiteral("'../' leaves the bundle");
  QTest::newRow("absolute") << QStringLiteral("/tmp/evil.yaml") << QStringLiteral("absolute path");
  QTest::newRow("drive") << QStringLiteral("C:/evil.yaml") << QStringLiteral("absolute path");
  QTest::newRow("backslash") << QStringLiteral("..\\evil.yaml") << QStringLiteral("backslash");
  QTest::newRow("truncated") << QString() << QStringLiteral("truncated");
  QTest::newRow("not a zip") << QStringLiteral("-") << QStringLiteral("not a zip archive");
}

void MainWindowTests::hostileBundleIsRefused() {
  QFETCH(QString, entry);
  QFETCH(QString, expected);
  QVERIFY(window_->openScene(samplePath(QStringLiteral("cube_on_slab"))));
  QTemporaryDir dir;
  QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("inner")));
  const QString bundle = dir.filePath(QStringLiteral("inner/hostile.catlas"));
  BundleContents contents;
  QString error;
  QVERIFY(collectBundle(samplePath(QStringLiteral("sphere_on_slab")), {}, {}, {}, {}, contents, &error));
  if (entry == QLatin1String("-")) {
    writeFile(bundle, "just text, not a zip");
  } else {
    if (!entry.isEmpty()) contents.files[entry] = "name: evil\n";
    QVERIFY2(writeBundle(bundle, contents, &error), qPrintable(error));
    if (entry.isEmpty()) {  // cut the zip in half: its central directory is gone
      QFile f(bundle);
      QVERIFY(f.resize(f.size() / 2));
    }
  }
  MessageBoxCatcher catcher;
  catcher.arm();
  QVERIFY(!window_->openBundle(bundle));
  QVERIFY(catcher.seen);
  QVERIFY2(catcher.text.contains(expected), qPrintable(catcher.text));
  QVERIFY2(catcher.text.contains(QStringLiteral("hostile.catlas")), qPrintable(catcher.text));
  if (!entry.isEmpty() && entry != QLatin1String("-")) QVERIFY(catcher.text.contains(entry));
  QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("evil.yaml"))));
  QVERIFY(!QFileInfo::exists(QStringLiteral("/tmp/evil.yaml")));
  QVERIFY(window_->isVisible());
  QCOMPARE(QString::fromStdString(window_->document()->scene().name), QStringLiteral("cube on a slab"));
}

int runMainWindowTests(int argc, char** argv) {
  MainWindowTests tests;
  return QTest::qExec(&tests, argc, argv);
}

#include "test_main_window.moc"
