#include "main_window.h"

#include "contact/appendix_a.h"
#include "contact/realise.h"

#include <algorithm>
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <cmath>
#include <iostream>

#include "cf_labels.h"
#include "contact/appendix_a.h"
#include "contact/realise.h"
#include "graph_export.h"
#include "graph_path.h"
#include "graph_view.h"
#include "io/graph_json.h"
#include "io/input_error.h"
#include "io/mesh_import.h"
#include "motion_dock.h"
#include "plan_dock.h"
#include "project_bundle.h"
#include "project_settings.h"
#include "scene_dock.h"
#include "seeds_dock.h"
#include "state_view_3d.h"
#include "step_size_dock.h"
#include "io/scene_export.h"
#include "undo_commands.h"
#include "window_capture.h"

namespace catlas::ui {
namespace {

constexpr int kMaxRecentFiles = 8;
constexpr int kLiveGraphIntervalMs = 400;
const QString kRecentKey = QStringLiteral("recentFiles");
const QString kLastSaveKey = QStringLiteral("autosave/lastExplicitSave");

// A above B (boxes apart), for a scene whose seeds could not be realised: a view placement only.
Pose abovePose(const SceneDocument& doc) {
  const Vec3 centreA = (doc.a().boxMin + doc.a().boxMax) / 2, centreB = (doc.b().boxMin + doc.b().boxMax) / 2;
  Pose p = Pose::Identity();
  p.translation() = Vec3(centreB.x() - centreA.x(), centreB.y() - centreA.y(),
                         doc.b().boxMax.z() - doc.a().boxMin.z() + 0.1 * doc.a().size());
  return p;
}

const GraphState* findStateById(const ContactGraph& g, int id) {
  for (const GraphState& s : g.states)
    if (s.id == id) return &s;
  return nullptr;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), runner_(new GenerationRunner(this)), undoStack_(new QUndoStack(this)) {
  setWindowIcon(QIcon(QStringLiteral(":/icons/contact-atlas.svg")));
  stateView_ = new StateView3D;
  graphView_ = new GraphView;
  splitter_ = new QSplitter(Qt::Horizontal);
  splitter_->addWidget(stateView_);
  splitter_->addWidget(graphView_);
  splitter_->setStretchFactor(0, 1);
  splitter_->setStretchFactor(1, 1);
  setCentralWidget(splitter_);
  createActions();
  createMenus();
  createToolBar();
  createDocks();
  createStatusBar();
  connectViews();
  restoreSettings();
  createAutosave();
  updateTitle();
}

void MainWindow::createAutosave() {
  autosave_ = new Autosave(Autosave::defaultDirectory(), [this](const QString& path, QString* error) {
    if (!doc_) {
      *error = tr("no project open");
      return false;
    }
    return writeProject(projectSnapshot(), path, error);
  }, this);
  const QSettings settings;
  autosave_->setIntervals(settings.value(QStringLiteral("autosave/intervalSeconds"), 120).toInt() * 1000,
                          settings.value(QStringLiteral("autosave/debounceMs"), 2000).toInt());
  if (!autosave_->claim())
    statusBar()->showMessage(tr("Another Contact Atlas owns the autosave: this window is not autosaved"));
  connect(autosave_, &Autosave::failed, this,
          [this](const QString& m) { statusBar()->showMessage(tr("Autosave failed: %1").arg(m)); });
  // Every authoring edit is an undo command: the stack's index moving is "the project changed".
  connect(undoStack_, &QUndoStack::indexChanged, this, [this] {
    if (!doc_) return;
    autosave_->markDirty();
    setModified(true);
  });
}

ProjectSnapshot MainWindow::projectSnapshot() const {
  return {&doc_->scene(), &seeds_, parameters_, graph_.get(), &review_};
}

bool MainWindow::offerRecovery(RecoveryChoice choice) {
  const std::optional<QString> file = autosave_->recoverable(QSettings().value(kLastSaveKey).toDateTime());
  if (!file || choice == RecoveryChoice::Keep) return false;
  if (choice == RecoveryChoice::Ask) {
    QMessageBox box(QMessageBox::Question, tr("Recover project"),
                    tr("Contact Atlas did not close cleanly. A project was autosaved at %1.\nRecover it?")
                        .arg(QFileInfo(*file).lastModified().toString(Qt::TextDate)),
                    QMessageBox::NoButton, this);
    QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.addButton(tr("Later"), QMessageBox::RejectRole);  // keeps the file for the next start
    box.exec();
    if (box.clickedButton() == discard) choice = RecoveryChoice::Discard;
    else if (box.clickedButton() == recover) choice = RecoveryChoice::Recover;
    else return false;
  }
  if (choice == RecoveryChoice::Discard) {
    autosave_->removeFile();
    return false;
  }
  recovering_ = true;
  const bool ok = openBundle(*file);
  recovering_ = false;
  if (!ok) return false;
  recovered_ = true;
  autosave_->adopt();
  autosave_->markDirty();  // unsaved work: it stays recoverable until it is saved
  setModified(true);
  updateTitle();
  statusBar()->showMessage(tr("Recovered the autosaved project: save it (Ctrl+S) to keep it"));
  return true;
}

// A checkable action for one on/off generation setting: toggling it is an undoable edit named by
// onText / offText (the action shows the setting again after an undo or a load).
QAction* MainWindow::settingToggle(const QString& text, const QString& tip, bool GenerationParameters::*setting,
                                   const QString& onText, const QString& offText) {
  auto* action = new QAction(text, this);
  action->setCheckable(true);
  action->setToolTip(tip);
  connect(action, &QAction::toggled, this, [this, setting, onText, offText](bool on) {
    if (on == parameters_.*setting) return;
    GenerationParameters p = parameters_;
    p.*setting = on;
    setGenerationParameters(p, on ? onText : offText);
  });
  return action;
}

// The settings the next run takes, where the window shows them (after an edit, its undo, a load).
void MainWindow::showGenerationSettings() {
  stepSizeDock_->setCurrentSettings(parameters_);
  multiChangeAction_->setChecked(parameters_.multiChangeMotions);
  metContactsAction_->setChecked(parameters_.metContacts);
}

void MainWindow::setGenerationParameters(const GenerationParameters& p, const QString& what) {
  if (!doc_) return;
  undoStack_->push(new GenerationSettingsCommand(what, parameters_, p, [this] { showGenerationSettings(); }));
}

bool MainWindow::measureStepSizes() {
  if (!doc_) return false;
  const Analysis& a = stateView_->currentAnalysis();
  if (a.penetration || a.cf.empty()) {
    reportError(tr("Cannot measure step sizes"), tr("the shown pose is not a contact state (no contact, or penetration)"));
    return false;
  }
  stepSizeDock_->show();
  stepSizeDock_->raise();
  stepSizeDock_->measure(doc_->model(), a.cf, stateView_->currentPose(),
                         stateDock_->shownTitle() + QStringLiteral(" ") + canonicalCfText(a.cf, doc_->a(), doc_->b()));
  return true;
}

void MainWindow::applyMeasuredSteps(double angularStep, double parametricStep) {
  GenerationParameters p = parameters_;
  p.angularStep = angularStep;
  p.parametricStep = parametricStep;
  setGenerationParameters(p, tr("Apply measured steps (angular %1\u00b0, parametric %2)")
                                 .arg(angularStep * 180 / M_PI, 0, 'f', 3).arg(parametricStep, 0, 'g', 4));
}

bool MainWindow::exportStateScene(const QString& path) {
  const auto format = sceneExportFormatForPath(path.toStdString());
  std::string error;
  if (!doc_) error = "open a scene first";
  else if (!format) error = path.toStdString() + ": the name must end in .gltf, .glb or .obj";
  else catlas::exportStateScene(doc_->mesh(true), stateView_->currentPose(), doc_->mesh(false), path.toStdString(), *format, &error);
  if (!error.empty()) {
    reportError(tr("Cannot export"), QString::fromStdString(error));
    return false;
  }
  statusBar()->showMessage(tr("Exported the shown state's scene to %1").arg(path), 5000);
  return true;
}

MainWindow::~MainWindow() {
  // The undo stack is a child: QWidget's destructor deletes it after this body, and ~QUndoStack clears
  // itself, emitting indexChanged into a lambda that reads this window's members, gone by then (UBSan
  // in the sanitizer suite). Nothing of this window may hear it.
  undoStack_->disconnect(this);
  runner_->cancel();
  runner_->waitForFinished();
  stepSizeDock_->clear();  // a running measurement uses doc_'s model: wait before doc_ goes
  seedsDock_->cancelFinding();  // and so does a seed search
}

void MainWindow::createActions() {
  openAction_ = new QAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open scene\u2026"), this);
  openAction_->setShortcut(QKeySequence::Open);
  connect(openAction_, &QAction::triggered, this, &MainWindow::openSceneDialog);
  openGraphAction_ = new QAction(tr("Open &graph\u2026"), this);
  openGraphAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(openGraphAction_, &QAction::triggered, this, &MainWindow::openGraphDialog);
  generateAction_ = new QAction(QIcon::fromTheme(QStringLiteral("system-run")), tr("&Generate graph"), this);
  generateAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
  connect(generateAction_, &QAction::triggered, this, [this] { startGeneration(); });
  completeAction_ = new QAction(tr("Generate and &complete by sampling\u2026"), this);
  completeAction_->setToolTip(tr("After the seeds' LN graphs, sample random contact configurations and grow from "
                                 "every contact formation the graph lacks (several rounds)"));
  connect(completeAction_, &QAction::triggered, this, &MainWindow::startCompletedGenerationDialog);
  continueAction_ = new QAction(tr("Con&tinue generation"), this);
  continueAction_->setToolTip(tr("Go on with the shown partial graph (a cancelled run's), with its own parameters"));
  continueAction_->setEnabled(false);
  connect(continueAction_, &QAction::triggered, this, [this] { continueGeneration(); });
  continueDroppingStaleAction_ = new QAction(tr("Continue, &dropping stale states"), this);
  continueDroppingStaleAction_->setToolTip(
      tr("Go on with the shown partial graph, first dropping the states and arcs this build no longer confirms "
         "(a graph an older build wrote) and expanding again the nodes at either end of the arcs dropped"));
  continueDroppingStaleAction_->setEnabled(false);
  connect(continueDroppingStaleAction_, &QAction::triggered, this, [this] { continueGeneration(true); });
  multiChangeAction_ = settingToggle(tr("Search finite motions for &several-PC changes"),
                                     tr("Also search guided motions and obstacle tracing for hypotheses that change two or "
                                        "more PCs at once from a state with two or more DOF (slow; generate "
                                        "--multi-change-motions)"),
                                     &GenerationParameters::multiChangeMotions, tr("Search several-PC changes"),
                                     tr("Check several-PC changes at C_i only"));
  metContactsAction_ = settingToggle(tr("Add the &contacts motions run into as states"),
                                     tr("Where a keep motion is blocked by a further contact (the state's PCs and a new "
                                        "one), make that configuration a state too: beyond the paper's hypotheses, "
                                        "which never add a PC (generate --met-contacts)"),
                                     &GenerationParameters::metContacts, tr("Add met contacts as states"),
                                     tr("The paper's hypotheses only"));
  cancelAction_ = new QAction(QIcon::fromTheme(QStringLiteral("process-stop")), tr("&Cancel generation"), this);
  cancelAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
  cancelAction_->setEnabled(false);
  connect(cancelAction_, &QAction::triggered, this, &MainWindow::cancelGeneration);
  fitAction_ = new QAction(QIcon::fromTheme(QStringLiteral("zoom-fit-best")), tr("&Fit 3D view"), this);
  fitAction_->setShortcut(QKeySequence(Qt::Key_F));
  connect(fitAction_, &QAction::triggered, stateView_, &StateView3D::fitView);
  fitGraphAction_ = new QAction(tr("Fit &graph"), this);
  fitGraphAction_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F));
  connect(fitGraphAction_, &QAction::triggered, graphView_, &GraphView::fitGraph);
  screenshotAction_ = new QAction(tr("Save &screenshot\u2026"), this);
  screenshotAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));  // Ctrl+Shift+S is Save as
  connect(screenshotAction_, &QAction::triggered, this, &MainWindow::saveScreenshotDialog);
  quitAction_ = new QAction(tr("&Quit"), this);
  quitAction_->setShortcut(QKeySequence::Quit);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(openAction_);
  file->addAction(openGraphAction_);
  file->addAction(tr("&Import mesh as object\u2026"), this, &MainWindow::importMeshDialog);
  file->addAction(tr("&Save project"), QKeySequence::Save, this, &MainWindow::saveBundleInPlace);
  file->addAction(tr("Save project &as\u2026"), QKeySequence::SaveAs, this, &MainWindow::saveBundleDialog);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addSeparator();
  QMenu* exportMenu = file->addMenu(tr("&Export"));
  exportMenu->addAction(tr("Graph view as &SVG\u2026"), this, [this] { exportDialog(true, tr("SVG images (*.svg)")); });
  exportMenu->addAction(tr("Graph view as &PNG\u2026"), this, [this] { exportDialog(true, tr("PNG images (*.png)")); });
  exportMenu->addSeparator();
  exportMenu->addAction(tr("Graph as &JSON\u2026"), this, [this] { exportDialog(false, tr("Graph JSON (*.json)")); });
  exportMenu->addAction(tr("Graph as Graph&ML\u2026"), this, [this] { exportDialog(false, tr("GraphML (*.graphml)")); });
  exportMenu->addAction(tr("Graph as &DOT\u2026"), this, [this] { exportDialog(false, tr("Graphviz DOT (*.dot *.gv)")); });
  exportMenu->addSeparator();
  exportMenu->addAction(tr("State as gl&TF / OBJ\u2026"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export state"), QString(),
                                                      tr("glTF 2 (*.gltf);;Binary glTF (*.glb);;Wavefront OBJ (*.obj)"));
    if (!path.isEmpty()) exportStateScene(path);
  });
  file->addAction(screenshotAction_);
  file->addSeparator();
  file->addAction(quitAction_);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z)});
  QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  // Seed picking by hand (the 3D view: Ctrl+drag moves A, Ctrl+Shift+drag turns it, Ctrl+wheel pushes it).
  keepContactsAction_ = edit->addAction(tr("&Keep contacts while moving A"));
  keepContactsAction_->setCheckable(true);
  keepContactsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
  edit->addAction(tr("&Snap picked elements into contact"), QKeySequence(Qt::CTRL | Qt::Key_J), this,
                  &MainWindow::snapPickedIntoContact);
  QMenu* graph = menuBar()->addMenu(tr("&Graph"));
  graph->addAction(generateAction_);
  graph->addAction(completeAction_);
  graph->addAction(continueAction_);
  graph->addAction(continueDroppingStaleAction_);
  graph->addAction(cancelAction_);
  graph->addSeparator();
  graph->addAction(multiChangeAction_);
  graph->addAction(metContactsAction_);
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewMenu_->addAction(fitAction_);
  viewMenu_->addAction(fitGraphAction_);
  viewMenu_->addSeparator();
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Contact Atlas"), this, &MainWindow::showAbout);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
  rebuildRecentMenu();
}

void MainWindow::createToolBar() {
  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName(QStringLiteral("MainToolBar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(openAction_);
  bar->addAction(generateAction_);
  bar->addAction(cancelAction_);
  bar->addAction(fitAction_);
  viewMenu_->addAction(bar->toggleViewAction());
}

void MainWindow::createDocks() {
  sceneDock_ = new SceneDock(this);
  seedsDock_ = new SeedsDock(this);
  stateDock_ = new StateDock(this);
  motionDock_ = new MotionDock(this);
  planDock_ = new PlanDock(this);
  stepSizeDock_ = new StepSizeDock(this);
  addDockWidget(Qt::LeftDockWidgetArea, sceneDock_);
  addDockWidget(Qt::LeftDockWidgetArea, seedsDock_);
  addDockWidget(Qt::RightDockWidgetArea, stateDock_);
  addDockWidget(Qt::RightDockWidgetArea, motionDock_);
  addDockWidget(Qt::LeftDockWidgetArea, planDock_);
  addDockWidget(Qt::RightDockWidgetArea, stepSizeDock_);
  tabifyDockWidget(motionDock_, stepSizeDock_);
  motionDock_->raise();
  for (QDockWidget* d : {static_cast<QDockWidget*>(sceneDock_), static_cast<QDockWidget*>(seedsDock_),
                         static_cast<QDockWidget*>(stateDock_), static_cast<QDockWidget*>(motionDock_), static_cast<QDockWidget*>(planDock_),
                         static_cast<QDockWidget*>(stepSizeDock_)})
    viewMenu_->addAction(d->toggleViewAction());
  resizeDocks({sceneDock_, stateDock_}, {300, 320}, Qt::Horizontal);
}

void MainWindow::createStatusBar() {
  cfLabel_ = new QLabel(tr("no scene"));
  cfLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  reviewLabel_ = new QLabel;
  reviewLabel_->setToolTip(tr("Hand-checked states of the graph (mark them in the State dock)"));
  progressLabel_ = new QLabel;
  progressBar_ = new QProgressBar;
  progressBar_->setRange(0, 0);
  progressBar_->setMaximumWidth(140);
  cancelButton_ = new QPushButton(tr("Cancel"));
  connect(cancelButton_, &QPushButton::clicked, this, &MainWindow::cancelGeneration);
  statusBar()->addPermanentWidget(reviewLabel_);
  statusBar()->addPermanentWidget(progressLabel_);
  statusBar()->addPermanentWidget(progressBar_);
  statusBar()->addPermanentWidget(cancelButton_);
  statusBar()->addPermanentWidget(cfLabel_);
  setGenerating(false);
}

void MainWindow::connectViews() {
  connect(graphView_, &GraphView::stateSelected, this, &MainWindow::selectState);
  connect(graphView_, &GraphView::arcSelected, this, &MainWindow::playArc);
  connect(graphView_, &GraphView::planStartRequested, planDock_, &PlanDock::setStart);
  connect(graphView_, &GraphView::planGoalRequested, planDock_, &PlanDock::setGoal);
  connect(planDock_, &PlanDock::planRequested, this, &MainWindow::planPath);
  connect(stateDock_, &StateDock::reviewRequested, this, &MainWindow::setReviewMark);
  connect(motionDock_, &MotionDock::frameShown, this,
          [this](int, const Pose& pose, const QString& caption) { showMotionFrame(pose, caption); });
  connect(stateView_, &StateView3D::elementPicked, this, [this](const QString& d) {
    statusBar()->showMessage(d.isEmpty() ? tr("nothing picked") : d);
  });
  connect(sceneDock_, &SceneDock::elementActivated, this, [this](const QString& d) { statusBar()->showMessage(d); });
  connect(seedsDock_, &SeedsDock::seedActivated, this, &MainWindow::showSeed);
  connect(stateView_, &StateView3D::poseDragRequested, this, &MainWindow::moveAByHand);
  connect(seedsDock_, &SeedsDock::addShownStateRequested, this, &MainWindow::addShownStateAsSeed);
  connect(seedsDock_, &SeedsDock::addTypedCfRequested, this, &MainWindow::addTypedSeed);
  connect(seedsDock_, &SeedsDock::removeRequested, this, &MainWindow::removeSeed);
  connect(seedsDock_, &SeedsDock::findSeedsRequested, this, [this] {
    if (!doc_) return;
    statusBar()->showMessage(tr("Finding seeds: sampling contacts and settling them\u2026"));
    seedsDock_->findSeeds(doc_->model(), 4);
  });
  connect(seedsDock_, &SeedsDock::seedsFound, this, &MainWindow::addFoundSeeds);
  connect(stepSizeDock_, &StepSizeDock::measureRequested, this, &MainWindow::measureStepSizes);
  connect(stepSizeDock_, &StepSizeDock::applyRequested, this, &MainWindow::applyMeasuredSteps);
  connect(runner_, &GenerationRunner::progressed, this, &MainWindow::onGenerationProgress);
  connect(runner_, &GenerationRunner::finished, this, &MainWindow::onGenerationFinished);
  connect(runner_, &GenerationRunner::failed, this, &MainWindow::onGenerationFailed);
  liveGraphTimer_.setSingleShot(true);
  liveGraphTimer_.setInterval(kLiveGraphIntervalMs);
  connect(&liveGraphTimer_, &QTimer::timeout, this, &MainWindow::refreshLiveGraph);
}

void MainWindow::restoreSettings() {
  QSettings settings;
  if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) resize(1440, 880);
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  const QByteArray split = settings.value(QStringLiteral("window/splitter")).toByteArray();
  if (split.isEmpty() || !splitter_->restoreState(split)) splitter_->setSizes({600, 500});
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!confirmUnsavedChanges(tr("quitting"))) {
    e->ignore();
    return;
  }
  runner_->cancel();
  autosave_->discard();  // a clean exit: nothing to recover
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("window/splitter"), splitter_->saveState());
  QMainWindow::closeEvent(e);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  lastError_ = message;
  statusBar()->showMessage(title + QStringLiteral(": ") + message);
  if (errorReporting_ == ErrorReporting::StandardError) std::cerr << "contact-atlas: " << message.toStdString() << "\n";
  else QMessageBox::critical(this, title, message);
}

// ---- scenes -------------------------------------------------------------------------------------

void MainWindow::openSceneDialog() {
  if (!confirmUnsavedChanges(tr("opening another scene"))) return;
  const QString dir = QFileInfo(QSettings().value(kRecentKey).toStringList().value(0)).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open scene or project"), dir,
                                                    tr("Scenes and projects (*.yaml *.yml *.catlas)"));
  if (!path.isEmpty()) openScene(path);
}

void MainWindow::importMeshDialog() {
  const QString mesh = QFileDialog::getOpenFileName(this, tr("Import mesh as object"), QString(),
                                                    tr("Meshes (*.stl *.obj *.ply *.off *.gltf *.glb)"));
  if (mesh.isEmpty()) return;
  bool chosen = false;
  const QString role = QInputDialog::getItem(this, tr("Import mesh as object"), tr("Object role (element names fA\u2026 or fB\u2026):"),
                                             {QStringLiteral("A"), QStringLiteral("B")}, 0, false, &chosen);
  if (!chosen) return;
  const QFileInfo info(mesh);
  const QString out = QFileDialog::getSaveFileName(this, tr("Write object file"), info.dir().filePath(info.completeBaseName() + QStringLiteral(".yaml")),
                                                   tr("Object files (*.yaml)"));
  if (!out.isEmpty()) importMeshAsObject(mesh, out, role);
}

bool MainWindow::importMeshAsObject(const QString& meshPath, const QString& objectPath, const QString& role) {
  try {
    std::string summary;
    const std::string yaml = meshObjectYaml(meshPath.toStdString(), role.toStdString(), {}, &summary);
    writeFileAtomically(objectPath.toStdString(), yaml);
    statusBar()->showMessage(tr("%1: %2; wrote %3").arg(meshPath, QString::fromStdString(summary), objectPath), 8000);
    return true;
  } catch (const InputError& e) {
    reportError(tr("Cannot import mesh"), QString::fromStdString(e.what()));
  } catch (const std::exception& e) {  // e.g. the object file cannot be written
    reportError(tr("Cannot import mesh"), QStringLiteral("%1: %2").arg(objectPath, QString::fromStdString(e.what())));
  }
  return false;
}

void MainWindow::openGraphDialog() {
  if (!doc_) {
    reportError(tr("Cannot open graph"), tr("open the graph's scene first: a graph names the scene's elements"));
    return;
  }
  const QString dir = QFileInfo(QString::fromStdString(doc_->scene().file)).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open graph"), dir, tr("Graph files (*.json)"));
  if (!path.isEmpty()) openGraph(path);
}

bool MainWindow::openGraph(const QString& path) {
  if (!doc_) {
    reportError(tr("Cannot open graph"), tr("%1: open the graph's scene first").arg(path));
    return false;
  }
  if (runner_->isRunning()) {
    reportError(tr("Cannot open graph"), tr("a generation is running: cancel it first"));
    return false;
  }
  std::shared_ptr<ContactGraph> graph;
  try {
    graph = std::make_shared<ContactGraph>(loadGraphFile(path.toStdString(), doc_->a(), doc_->b()));
  } catch (const InputError& e) {
    reportError(tr("Cannot open graph"), QString::fromStdString(e.what()));  // names file and element
    return false;
  } catch (const std::exception& e) {
    // e.g. nlohmann's type errors (a string where a number belongs): they do not name the file.
    reportError(tr("Cannot open graph"), QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
    return false;
  }
  showGraph(graph);
  graphPath_ = QFileInfo(path).absoluteFilePath();
  loadReviewForGraph();
  statusBar()->showMessage(tr("Opened graph %1 (%2 states, %3 arcs)").arg(path).arg(graph->states.size()).arg(graph->arcs.size()), 5000);
  return true;
}

bool MainWindow::openScene(const QString& path) {
  if (path.endsWith(QStringLiteral(".catlas"), Qt::CaseInsensitive)) return openBundle(path);
  try {
    auto doc = SceneDocument::open(path.toStdString());
    std::vector<SeedEntry> seeds;
    for (const SeedState& s : doc->sceneSeeds()) seeds.push_back(realiseSeed(*doc, s));
    setDocument(std::move(doc), std::move(seeds));
  } catch (const InputError& e) {
    reportError(tr("Cannot open scene"), QString::fromStdString(e.what()));
    return false;
  } catch (const std::exception& e) {
    reportError(tr("Cannot open scene"), QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
    return false;
  }
  addRecentFile(QFileInfo(path).absoluteFilePath());
  statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
  return true;
}

bool MainWindow::openBundle(const QString& path) {
  BundleContents contents;
  QString error;
  auto dir = std::make_unique<QTemporaryDir>();
  if (!readBundle(path, contents, &error) || !dir->isValid() || !extractBundle(contents, dir->path(), &error)) {
    reportError(tr("Cannot open project"), error.isEmpty() ? tr("%1: no temporary folder to open it in").arg(path) : error);
    return false;
  }
  if (!openScene(QDir(dir->path()).filePath(contents.sceneEntry))) return false;
  bundleDir_ = std::move(dir);  // after openScene: the scene now lives in this folder
  if (!contents.graphEntry.isEmpty() && !openGraph(QDir(bundleDir_->path()).filePath(contents.graphEntry))) return false;
  applyProjectSettings(contents, path);
  if (!recovering_) {
    addRecentFile(QFileInfo(path).absoluteFilePath());
    autosave_->markClean();  // just opened: the bundle itself is the saved state
    bundlePath_ = QFileInfo(path).absoluteFilePath();
    setModified(false);
  }
  updateTitle();
  statusBar()->showMessage(tr("Opened project %1").arg(path), 5000);
  return true;
}

// The bundle's seeds and generation settings replace the scene file's (a bundle without settings.json,
// written before they were kept, keeps the scene's). A bad settings.json is reported and the scene's
// seeds and steps stay: the project still opens.
void MainWindow::applyProjectSettings(const BundleContents& contents, const QString& bundle) {
  if (contents.settingsEntry.isEmpty()) return;
  ProjectSettings settings;
  QString error;
  if (!projectSettingsFromJson(contents.files.at(contents.settingsEntry), bundle + QLatin1Char(':') + contents.settingsEntry,
                               doc_->a(), doc_->b(), doc_->generationParameters(), settings, &error)) {
    reportError(tr("Cannot read project settings"), error);
    return;
  }
  parameters_ = settings.parameters;
  showGenerationSettings();
  seeds_.clear();
  for (const SeedState& s : settings.seeds) seeds_.push_back(realiseSeed(*doc_, s));
  refreshSeeds();
  if (!graph_) showInitialState();
}

void MainWindow::saveBundleDialog() {
  if (!doc_) {
    reportError(tr("Cannot save project"), tr("open a scene first"));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Save project bundle"), QString(), tr("Contact Atlas projects (*.catlas)"));
  if (!path.isEmpty()) saveBundle(path);
}

bool MainWindow::saveBundle(const QString& path) {
  if (!doc_) return false;
  QString error;
  if (!writeProject(projectSnapshot(), path, &error)) {
    reportError(tr("Cannot save project"), error);
    return false;
  }
  QSettings().setValue(kLastSaveKey, QDateTime::currentDateTime());
  autosave_->markClean();  // the saved bundle is newer than anything the autosave holds
  recovered_ = false;
  bundlePath_ = QFileInfo(path).absoluteFilePath();
  setModified(false);
  updateTitle();
  statusBar()->showMessage(tr("Saved project %1").arg(path), 5000);
  return true;
}

void MainWindow::setDocument(std::shared_ptr<SceneDocument> doc, std::vector<SeedEntry> seeds) {
  runner_->cancel();
  runner_->waitForFinished();
  stepSizeDock_->clear();  // waits for a measurement on the old document's model
  seedsDock_->cancelFinding();  // and for a seed search, whose seeds were the old document's
  doc_ = std::move(doc);
  seeds_ = std::move(seeds);
  parameters_ = doc_->generationParameters();
  showGenerationSettings();
  recovered_ = false;
  bundlePath_.clear();  // openBundle sets it again once the bundle's scene is open
  graph_.reset();
  graphPath_.clear();
  motionDock_->clear();
  refreshPlanStates();
  review_.clear();
  undoStack_->clear();
  refreshReviewViews();
  pendingSnapshot_ = {};
  stateView_->setDocument(doc_);
  graphView_->setDocument(doc_);
  sceneDock_->setDocument(doc_.get());
  refreshSeeds();
  showInitialState();
  stateView_->fitView();
  setModified(false);
  updateTitle();
  if (!recovering_) autosave_->markClean();  // a freshly opened scene has nothing to recover
}

void MainWindow::showInitialState() {
  for (size_t i = 0; i < seeds_.size(); ++i)
    if (seeds_[i].realised.ok) {
      showSeed(int(i));
      return;
    }
  if (!seeds_.empty() && seeds_.front().seed.pose) {
    showSeed(0);
    return;
  }
  const Pose pose = abovePose(*doc_);
  showShownState({tr("A above B (no realised seed)"), -1, std::nullopt, -1, pose, doc_->analyseAt(pose)});
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList files = settings.value(kRecentKey).toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue(kRecentKey, files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = QSettings().value(kRecentKey).toStringList();
  for (const QString& f : files)
    recentMenu_->addAction(QFileInfo(f).dir().dirName() + QLatin1Char('/') + QFileInfo(f).fileName(), this,
                           [this, f] {
                             if (confirmUnsavedChanges(tr("opening another scene"))) openScene(f);
                           });
  recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::saveScreenshotDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), QString(), tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (!captureWindow(this).save(path)) reportError(tr("Cannot save screenshot"), tr("could not write %1").arg(path));
}

void MainWindow::exportDialog(bool picture, const QString& filter) {
  if (!graph_) {
    reportError(tr("Cannot export"), tr("there is no graph to export: open or generate one"));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Export"), QFileInfo(graphPath_).absolutePath(), filter);
  if (path.isEmpty()) return;
  picture ? exportGraphView(path) : exportGraph(path);
}

bool MainWindow::exportGraphView(const QString& path) {
  QString error;
  const QString title = doc_ ? QString::fromStdString(doc_->scene().name) : tr("contact state graph");
  if (!graph_ || !exportGraphPicture(*graphView_->graphicsScene(), path, title, &error)) {
    reportError(tr("Cannot export"), graph_ ? error : tr("there is no graph to export"));
    return false;
  }
  statusBar()->showMessage(tr("Exported the graph view to %1").arg(path), 5000);
  return true;
}

bool MainWindow::exportGraph(const QString& path) {
  const auto format = graphFormatForPath(path);
  QString error;
  if (!graph_) error = tr("there is no graph to export");
  else if (!format) error = tr("%1: the name must end in .json, .graphml or .dot").arg(path);
  else exportGraphFile(*graph_, *doc_, path, *format, &error);
  if (!error.isEmpty()) {
    reportError(tr("Cannot export"), error);
    return false;
  }
  if (*format == GraphFileFormat::Json) {  // the graph now has a file: keep its marks beside it
    graphPath_ = QFileInfo(path).absoluteFilePath();
    reviewWritable_ = true;
    if (!review_.empty()) saveReview();
  }
  statusBar()->showMessage(tr("Exported the graph to %1").arg(path), 5000);
  return true;
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About Contact Atlas"),
                     tr("<b>Contact Atlas</b> %1<br>Contact state graphs between 3D curved objects, after Tang &amp; "
                        "Xiao, \u201cAutomatic Generation of High-level Contact State Space between 3D Curved "
                        "Objects\u201d (IJRR 2008).")
                         .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::updateTitle() {
  QString title = tr("Contact Atlas");
  if (doc_) title += QStringLiteral(" \u2014 ") + QString::fromStdString(doc_->scene().name);
  if (graph_) title += graph_->partial ? tr(" \u2014 partial graph") : tr(" \u2014 %1 states").arg(graph_->states.size());
  if (recovered_) title += tr(" (recovered, not saved)");
  setWindowTitle(title + QStringLiteral("[*]"));  // Qt shows the "*" while the window is modified
}

void MainWindow::setModified(bool modified) {
  modified_ = modified;
  setWindowModified(modified);
}

bool MainWindow::confirmUnsavedChanges(const QString& beforeWhat) {
  if (!doc_ || !modified_) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"),
      tr("The project has changes not saved in a bundle (seeds, settings, review marks or a generated graph).\n"
         "Save them before %1?").arg(beforeWhat),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Discard) return true;
  if (answer != QMessageBox::Save) return false;
  QString path = bundlePath_;
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(this, tr("Save project bundle"), QString(), tr("Contact Atlas projects (*.catlas)"));
  return !path.isEmpty() && saveBundle(path);  // a failed save is reported and keeps the work open
}

void MainWindow::saveBundleInPlace() {
  if (bundlePath_.isEmpty()) saveBundleDialog();
  else saveBundle(bundlePath_);
}

QString MainWindow::liveCfText() const { return cfLabel_->text(); }

// ---- shown state ---------------------------------------------------------------------------------

void MainWindow::showShownState(const ShownState& state) {
  stateView_->showState(state.pose, state.analysis, state.title);
  stateDock_->showState(state, *doc_);
  if (state.stateId >= 0) stateDock_->setReviewMark(review_.mark(state.stateId));
  const QString live = canonicalCfText(state.analysis.cf, doc_->a(), doc_->b());
  cfLabel_->setText(state.analysis.penetration ? tr("penetration (depth %1)").arg(state.analysis.depth)
                                               : tr("CF %1").arg(live));
}

bool MainWindow::selectState(int stateId) {
  const GraphState* s = graph_ ? findStateById(*graph_, stateId) : nullptr;
  if (!s) return false;
  motionDock_->pause();  // a playing motion would overwrite the state asked for
  const QString title = tr("state %1%2").arg(stateId).arg(s->seed ? tr(" (seed)") : QString());
  showShownState({title, stateId, s->cf, s->dof, s->pose, doc_->analyseAt(s->pose)});
  graphView_->highlightState(stateId);
  return true;
}

// A frame of a playing motion: the live CF is analyse() at the frame's pose, whatever the arc's ends say.
void MainWindow::showMotionFrame(const Pose& pose, const QString& caption) {
  if (!doc_) return;
  showShownState({caption, -1, std::nullopt, -1, pose, doc_->analyseAt(pose)});
}

bool MainWindow::playArc(int arcIndex) {
  if (!graph_ || arcIndex < 0 || arcIndex >= int(graph_->arcs.size())) return false;
  const GraphArc& arc = graph_->arcs[size_t(arcIndex)];
  const QString name = tr("arc %1: state %2 \u2192 state %3").arg(arcIndex).arg(arc.from).arg(arc.to);
  const QString how = arc.poses.empty() ? tr("no recorded motion: its end states only")
                                        : tr("%1, %2 poses").arg(QString::fromStdString(arc.motion)).arg(arc.poses.size()) +
                                              (arc.search.empty() ? QString() : tr(", %1 search").arg(QString::fromStdString(arc.search)));
  graphView_->highlightArc(arcIndex);
  motionDock_->setMotion(name + QStringLiteral(" (") + how + QLatin1Char(')'), arcMotion(*graph_, arcIndex, false), {0},
                         {name});
  motionDock_->show();
  motionDock_->raise();
  motionDock_->play();
  return true;
}

bool MainWindow::planPath(int start, int goal) {
  if (!graph_) return false;
  planDock_->setStart(start);
  planDock_->setGoal(goal);
  const auto path = shortestPath(*graph_, start, goal);
  if (!path) {
    graphView_->setPath({}, {});
    planDock_->setResult(tr("No path from state %1 to state %2: they are in different components of the graph.")
                             .arg(start).arg(goal));
    return false;
  }
  graphView_->setPath(path->states, path->arcs);
  QStringList states, titles;
  for (int id : path->states) states << QString::number(id);
  for (size_t i = 0; i < path->arcs.size(); ++i)
    titles << tr("arc %1: state %2 \u2192 state %3").arg(path->arcs[i]).arg(path->states[i]).arg(path->states[i + 1]);
  planDock_->setResult(tr("%n transition(s): states %1", nullptr, int(path->arcs.size())).arg(states.join(QStringLiteral(" \u2192 "))));
  if (path->arcs.empty()) return selectState(start);
  PathMotion motion = pathMotion(*graph_, *path);
  motionDock_->setMotion(tr("path %1").arg(states.join(QStringLiteral(" \u2192 "))), std::move(motion.poses),
                         std::move(motion.arcStarts), titles);
  motionDock_->show();
  motionDock_->raise();
  motionDock_->play();
  return true;
}

// ---- hand-checking -------------------------------------------------------------------------------

void MainWindow::loadReviewForGraph() {
  std::map<int, QString> cfs;
  for (const GraphState& s : graph_->states) cfs[s.id] = canonicalCfText(s.cf, doc_->a(), doc_->b());
  QString error;
  QStringList dropped;
  const QString sidecar = reviewSidecarPath(graphPath_);
  reviewWritable_ = loadReviewMarks(review_, sidecar, cfs, &error, &dropped);
  if (!reviewWritable_)
    reportError(tr("Cannot read review marks"), error + tr("\nMarks made now are not saved over it: fix or remove the file."));
  else if (!dropped.isEmpty())
    statusBar()->showMessage(tr("%n stale review mark(s) dropped: %1", nullptr, int(dropped.size())).arg(dropped.join(QStringLiteral("; "))));
  refreshReviewViews();
}

bool MainWindow::setReviewMark(int stateId, ReviewStatus status, const QString& note) {
  const GraphState* s = graph_ ? findStateById(*graph_, stateId) : nullptr;
  if (!s) return false;
  const ReviewMark mark{status, note.trimmed(), canonicalCfText(s->cf, doc_->a(), doc_->b())};
  if (review_.mark(stateId) == mark || (mark.isEmpty() && review_.mark(stateId).isEmpty())) return true;
  undoStack_->push(new ReviewMarkCommand(review_, stateId, mark, [this](int id) { reviewChanged(id); }));
  return true;
}

void MainWindow::reviewChanged(int stateId) {
  saveReview();
  refreshReviewViews();
  if (stateDock_->shownStateId() == stateId) stateDock_->setReviewMark(review_.mark(stateId));
}

void MainWindow::saveReview() {
  if (graphPath_.isEmpty()) {
    statusBar()->showMessage(tr("Review marks are kept in memory only: export the graph as JSON to keep them beside it"));
    return;
  }
  const QString sidecar = reviewSidecarPath(graphPath_);
  if (!reviewWritable_) {
    statusBar()->showMessage(tr("Review marks not saved: %1 could not be read, so it is not overwritten").arg(sidecar));
    return;
  }
  QString error;
  if (!saveReviewMarks(review_, sidecar, QFileInfo(graphPath_).fileName(), &error)) reportError(tr("Cannot save review marks"), error);
}

QString MainWindow::reviewCountsText() const { return reviewLabel_->text(); }

void MainWindow::refreshReviewViews() {
  std::map<int, ReviewStatus> statuses;
  for (const auto& [id, mark] : review_.all()) statuses[id] = mark.status;
  graphView_->setReviewStatuses(statuses);
  reviewLabel_->setVisible(graph_ != nullptr);
  if (!graph_) return;
  const ReviewCounts c = review_.counts(*graph_);
  reviewLabel_->setText(tr("%1 confirmed, %2 rejected, %3 unreviewed").arg(c.confirmed).arg(c.rejected).arg(c.unreviewed));
  if (stateDock_->shownStateId() >= 0) stateDock_->setReviewMark(review_.mark(stateDock_->shownStateId()));
}

void MainWindow::refreshPlanStates() {
  std::vector<std::pair<int, QString>> states;
  if (graph_ && doc_)
    for (const GraphState& s : graph_->states) states.emplace_back(s.id, canonicalCfText(s.cf, doc_->a(), doc_->b()));
  planDock_->setStates(states);
}

bool MainWindow::showSeed(int index) {
  if (!doc_ || index < 0 || index >= int(seeds_.size())) return false;
  motionDock_->pause();
  const SeedEntry& e = seeds_[size_t(index)];
  const Pose pose = e.realised.ok ? e.realised.pose : e.seed.pose.value_or(abovePose(*doc_));
  const QString title = e.realised.ok ? tr("seed %1").arg(index + 1) : tr("seed %1 (not realised)").arg(index + 1);
  showShownState({title, -1, e.seed.cf, contactDof(e.seed.cf, doc_->a(), doc_->b()), pose, doc_->analyseAt(pose)});
  seedsDock_->setCurrentSeed(index);
  return true;
}

// ---- seeds ---------------------------------------------------------------------------------------

void MainWindow::refreshSeeds() { seedsDock_->setSeeds(seeds_, doc_.get()); }

// ---- moving A by hand (seed picking) ---------------------------------------------------------------

void MainWindow::setKeepContactsWhileMoving(bool keep) { keepContactsAction_->setChecked(keep); }

bool MainWindow::moveAByHand(const Pose& proposed) {
  if (!doc_ || !proposed.matrix().allFinite()) return false;
  motionDock_->pause();  // a playing motion would take the view back
  const Analysis& shown = stateView_->currentAnalysis();
  ShownState state{tr("moved by hand"), -1, std::nullopt, -1, proposed, {}};
  if (keepContactsAction_->isChecked() && !shown.cf.empty() && !shown.penetration) {
    RealiseOptions once;  // a projection onto the shown CF's configurations, from the proposed pose
    once.starts = 1;
    once.iterations = 40;
    const RealiseResult kept = realise(doc_->model(), shown.cf, proposed, once);
    if (!kept.ok) {
      statusBar()->showMessage(tr("A cannot move there and keep %1").arg(canonicalCfText(shown.cf, doc_->a(), doc_->b())), 3000);
      return false;
    }
    state.title = tr("moved by hand, contacts kept");
    state.recordedCf = shown.cf;
    state.pose = kept.pose;
    state.analysis = kept.analysis;
  } else {
    state.analysis = doc_->analyseAt(proposed);
  }
  showShownState(state);
  return true;
}

bool MainWindow::snapPickedIntoContact() {
  if (!doc_) return false;
  const std::optional<ElementRef> ea = stateView_->pickedOnA(), eb = stateView_->pickedOnB();
  if (!ea || !eb) {
    reportError(tr("Cannot snap"), tr("pick an element of A and an element of B first (click them in the 3D view)"));
    return false;
  }
  const Analysis& shown = stateView_->currentAnalysis();
  ContactFormation base = shown.penetration ? ContactFormation() : shown.cf;
  const std::string pair = doc_->a().elementName(*ea) + " and " + doc_->b().elementName(*eb);
  const std::vector<ContactType> types = possibleTypes(doc_->a(), *ea, doc_->b(), *eb);
  if (types.empty()) {
    reportError(tr("Cannot snap"), tr("App. A allows no contact between %1").arg(QString::fromStdString(pair)));
    return false;
  }
  for (const ContactType type : types) {  // App. A's order: the most general contact first
    ContactFormation cf = base;
    cf.add(PrincipalContact{*ea, *eb, type});
    RealiseResult r = realise(doc_->model(), cf, stateView_->currentPose());
    // Nothing else to keep: A may go wherever that contact is possible (e.g. round to a side face).
    if (!r.ok && base.empty()) r = realiseAnywhere(doc_->model(), cf);
    if (!r.ok) continue;
    showShownState({tr("snapped"), -1, cf, -1, r.pose, r.analysis});
    return true;
  }
  reportError(tr("Cannot snap"), tr("no pose near the shown one puts %1 into contact while keeping %2")
                                     .arg(QString::fromStdString(pair), canonicalCfText(base, doc_->a(), doc_->b())));
  return false;
}

void MainWindow::addShownStateAsSeed() {
  if (!doc_) return;
  const Analysis& a = stateView_->currentAnalysis();
  if (a.penetration || a.cf.empty()) {
    reportError(tr("Cannot add seed"), tr("the shown pose is not a contact state (no contact, or penetration)"));
    return;
  }
  pushSeedInsert(realiseSeed(*doc_, SeedState{a.cf, stateView_->currentPose()}));
}

// Found seeds hold their CF at their poses (settled configurations) and are kept there (sampled
// seeds, realiseSeed). Seeds already in the list (by CF) are not added again; the new ones are one
// undo step.
void MainWindow::addFoundSeeds(const std::vector<SampledCF>& found) {
  if (!doc_) return;
  std::vector<SeedEntry> fresh;
  for (const SampledCF& f : found) {
    const bool known = std::any_of(seeds_.begin(), seeds_.end(), [&](const SeedEntry& e) { return e.seed.cf == f.cf; });
    if (known) continue;
    fresh.push_back(realiseSeed(*doc_, SeedState{f.cf, f.pose, true}));
  }
  if (!fresh.empty()) {
    undoStack_->beginMacro(tr("Find seeds"));
    for (SeedEntry& e : fresh) pushSeedInsert(std::move(e));
    undoStack_->endMacro();
  }
  statusBar()->showMessage(tr("Found %1 seeds by sampling and settling, %2 of them new").arg(found.size()).arg(fresh.size()), 10000);
}

void MainWindow::pushSeedInsert(SeedEntry entry) {
  const QString text = tr("Add seed %1").arg(canonicalCfText(entry.seed.cf, doc_->a(), doc_->b()));
  undoStack_->push(new SeedEditCommand(text, seeds_, int(seeds_.size()), std::move(entry), [this] { refreshSeeds(); }));
}

void MainWindow::addTypedSeed(const QString& cfText) {
  if (!doc_) return;
  try {
    const ContactFormation cf = parseContactFormation(cfText.toStdString(), doc_->a(), doc_->b());
    pushSeedInsert(realiseSeed(*doc_, SeedState{cf, stateView_->currentPose()}));
  } catch (const std::exception& e) {
    reportError(tr("Cannot add seed"), QString::fromStdString(e.what()));
    return;
  }
  if (!seeds_.back().realised.ok)
    statusBar()->showMessage(tr("seed not realised: %1").arg(QString::fromStdString(seeds_.back().realised.message)));
  showSeed(int(seeds_.size()) - 1);
}

void MainWindow::removeSeed(int index) {
  if (index < 0 || index >= int(seeds_.size())) return;
  const QString text = tr("Remove seed %1").arg(canonicalCfText(seeds_[size_t(index)].seed.cf, doc_->a(), doc_->b()));
  undoStack_->push(new SeedEditCommand(text, seeds_, index, std::nullopt, [this] { refreshSeeds(); }));
}

// ---- generation ----------------------------------------------------------------------------------

void MainWindow::startCompletedGenerationDialog() {
  bool ok = false;
  const int samples = QInputDialog::getInt(this, tr("Generate and complete"),
                                           tr("Random contact configurations per completion round:"), 2000, 1, 1000000,
                                           500, &ok);
  if (ok) startGeneration(samples);
}

bool MainWindow::startGeneration(int completionSamples) {
  if (!doc_) {
    reportError(tr("Cannot generate"), tr("open a scene first"));
    return false;
  }
  if (seeds_.empty()) {
    reportError(tr("Cannot generate"), tr("the scene has no seed states: add one in the Seeds dock"));
    return false;
  }
  GenerationParameters run = parameters_;
  run.completionSamples = std::max(0, completionSamples);
  if (completionSamples > 0) run.completionSettles = kDefaultSettlesPerCF;  // as the CLI's --complete
  if (!runner_->start(doc_, generatorSeeds(seeds_), run)) return false;
  graph_.reset();
  refreshPlanStates();
  showRunStarted();
  return true;
}

// A run has started: the shown graph is no longer a file's, and its live growth takes over the view.
void MainWindow::showRunStarted() {
  graphPath_.clear();
  motionDock_->clear();
  setGenerating(true);
  updateProgressLabel({});
  updateTitle();
}

bool MainWindow::continueGeneration(bool dropStale) {
  if (!doc_ || !graph_ || !graph_->partial) {
    reportError(tr("Cannot continue"), tr("no partial graph is shown: continue goes on with a cancelled run's graph"));
    return false;
  }
  GenerationParameters run = graph_->parameters;  // the states were found with these
  run.threads = parameters_.threads;
  ResumeOptions options;
  options.dropStale = dropStale;
  if (!runner_->start(doc_, generatorSeeds(seeds_), run, graph_, options)) return false;
  showRunStarted();
  return true;
}

void MainWindow::cancelGeneration() {
  runner_->cancel();
  cancelButton_->setEnabled(false);
  progressLabel_->setText(progressLabel_->text() + tr(" \u2014 cancelling\u2026"));
}

void MainWindow::setGenerating(bool running) {
  generateAction_->setEnabled(!running);
  completeAction_->setEnabled(!running);
  cancelAction_->setEnabled(running);
  continueAction_->setEnabled(!running && graph_ && graph_->partial);
  continueDroppingStaleAction_->setEnabled(continueAction_->isEnabled());
  progressBar_->setVisible(running);
  cancelButton_->setVisible(running);
  cancelButton_->setEnabled(running);
  if (!running) liveGraphTimer_.stop();
}

void MainWindow::updateProgressLabel(const GenerationProgress& p) {
  QString text = tr("%1 states, %2 hypotheses, queue %3, %4 s").arg(p.states).arg(p.hypotheses).arg(p.queue).arg(p.elapsed, 0, 'f', 1);
  if (!p.phase.empty()) text += QStringLiteral(" \u2014 ") + QString::fromStdString(p.phase) + QStringLiteral("\u2026");
  progressLabel_->setText(text);
}

void MainWindow::onGenerationProgress(const GraphSnapshot& snapshot) {
  if (!runner_->isRunning()) return;  // a late snapshot of a finished run
  pendingSnapshot_ = snapshot;
  updateProgressLabel(snapshot.progress);
  if (!liveGraphTimer_.isActive()) liveGraphTimer_.start();
}

void MainWindow::refreshLiveGraph() {
  if (!pendingSnapshot_.graph || !runner_->isRunning()) return;
  graphView_->setGraph(pendingSnapshot_.graph);
}

void MainWindow::showGraph(std::shared_ptr<const ContactGraph> graph) {
  graph_ = std::move(graph);
  continueAction_->setEnabled(!runner_->isRunning() && graph_ && graph_->partial);
  continueDroppingStaleAction_->setEnabled(continueAction_->isEnabled());
  graphView_->setGraph(graph_);
  motionDock_->clear();
  refreshPlanStates();
  review_.clear();
  reviewWritable_ = true;
  undoStack_->clear();
  refreshReviewViews();
  updateTitle();
  if (graph_ && !graph_->states.empty()) selectState(graph_->states.front().id);
}

void MainWindow::onGenerationFinished(const GraphSnapshot& snapshot) {
  setGenerating(false);
  pendingSnapshot_ = {};
  showGraph(snapshot.graph);
  autosave_->markDirty();  // a generated graph is work worth recovering
  setModified(true);
  updateProgressLabel(snapshot.progress);
  const QString how = graph_->partial ? tr("cancelled: partial graph") : tr("done");
  progressLabel_->setText(progressLabel_->text() + QStringLiteral(" \u2014 ") + how);
  statusBar()->showMessage(tr("Generation %1").arg(how));
  Q_EMIT generationFinished();
}

void MainWindow::onGenerationFailed(const QString& message) {
  setGenerating(false);
  // Core names the command-line option for a stale partial graph; here it is a menu entry.
  QString shown = message;
  shown.replace(QStringLiteral("(--drop-stale)"), tr("(Graph > Continue, dropping stale states)"));
  reportError(tr("Generation failed"), shown);
  Q_EMIT generationFinished();
}

}  // namespace catlas::ui
