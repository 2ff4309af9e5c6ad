#pragma once
// The main window of contact-atlas: the 3D state view and the graph view side by side (a splitter),
// docks for the scene's elements, the seeds and the shown state, menus, a toolbar, recent files
// (QSettings), and a status bar with the live CF and the generation progress. Bad input never closes
// it: every error goes to a dialog (or to stderr in batch mode).
#include <QMainWindow>
#include <QTemporaryDir>
#include <QTimer>
#include <memory>
#include <vector>

#include "autosave.h"
#include "generation_runner.h"
#include "graph/audit.h"
#include "project_io.h"
#include "review_marks.h"
#include "scene_document.h"
#include "seed_list.h"
#include "state_dock.h"

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSplitter;
class QUndoStack;

namespace catlas::ui {

class GraphView;
class MotionDock;
class PlanDock;
class SceneDock;
class SeedsDock;
class StateView3D;
class StepSizeDock;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  enum class ErrorReporting { Dialog, StandardError };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  bool openScene(const QString& path);
  // Reads a graph JSON file (docs/graph-format.md) of the open scene with core's reader and shows it;
  // a bad file is reported (naming file and problem) and the shown graph stays.
  bool openGraph(const QString& path);
  // Project bundles (.catlas): scene, object files, graph and review marks in one zip. Opening
  // extracts into a private temporary folder; saving writes the bundle atomically.
  // Seeds and generation settings are kept in the bundle too (settings.json, project_settings.h).
  bool openBundle(const QString& path);
  // File > Import mesh as object: a closed mesh (STL, OBJ, PLY, OFF, glTF) written as an object file
  // (core's mesh import, as `catlas import-mesh`) that scene files can name; role "A" or "B" picks the
  // element names (fA0 / fB0 ...). Errors are reported naming the file; false then.
  bool importMeshAsObject(const QString& meshPath, const QString& objectPath, const QString& role);
  bool saveBundle(const QString& path);
  // Crash recovery (autosave.h): what to do with the autosave a dead session left. Ask shows a dialog
  // (Recover / Discard / Later); the others never block (tests, --screenshot, --recover / --no-recover).
  enum class RecoveryChoice { Ask, Recover, Discard, Keep };
  // True when the autosave was recovered (it is then the shown, unsaved project).
  bool offerRecovery(RecoveryChoice choice);
  Autosave* autosave() const { return autosave_; }
  bool isRecoveredProject() const { return recovered_; }
  // The settings the next generation runs with: the scene's steps, or the bundle's, or as edited.
  const GenerationParameters& generationParameters() const { return parameters_; }
  // An undoable edit (Edit > Undo restores the previous settings).
  void setGenerationParameters(const GenerationParameters& p, const QString& what);
  QString graphPath() const { return graphPath_; }
  // completionSamples > 0: after the seeds' LN graphs, audit-guided completion with that many random
  // contact configurations per round (generate --complete).
  bool startGeneration(int completionSamples = 0);
  // Graph > Generate and complete: asks for the sample count, then starts.
  void startCompletedGenerationDialog();
  // Graph > Continue generation: goes on with the shown partial graph (a cancelled run's, or one
  // opened from a file), with its own parameters (generate --resume); false when there is none.
  // dropStale (Graph > Continue, dropping stale states; generate --resume --drop-stale): first drop
  // the states and arcs this build's analyse() no longer confirms (a graph an older build wrote), and
  // expand again the nodes at both ends of each dropped arc. Without it such a graph is refused, naming the state.
  bool continueGeneration(bool dropStale = false);
  void cancelGeneration();
  bool isGenerating() const { return runner_->isRunning(); }
  bool selectState(int stateId);
  // Shows a graph of this scene (a finished generation's, or one read from a file).
  void showGraph(std::shared_ptr<const ContactGraph> graph);
  bool showSeed(int index);
  // Seed picking by hand. moveAByHand shows A at the proposed pose (the 3D view's Ctrl+drag) with its
  // live CF; with "keep contacts" on, the pose is first pulled back onto the shown CF (realise from the
  // proposed pose), and a move that cannot keep it is refused (false). snapPickedIntoContact adds a PC
  // between the elements last picked on A and on B to the shown contacts (the first type App. A allows
  // that realises from the shown pose) and shows the pose found; false, with the reason, otherwise.
  bool moveAByHand(const Pose& proposed);
  void setKeepContactsWhileMoving(bool keep);
  bool snapPickedIntoContact();
  // Plays the arc's recorded transition motion in the 3D view (the Motion dock's play / pause / scrub).
  bool playArc(int arcIndex);
  // Shortest path (fewest arcs, arcs usable both ways) from start to goal: highlighted in the graph
  // view and its motions played one after another. False when there is none.
  bool planPath(int start, int goal);
  // Hand-checking: marks a graph state (saved at once to the graph's sidecar graph.review.json).
  bool setReviewMark(int stateId, ReviewStatus status, const QString& note);
  const ReviewMarks& reviewMarks() const { return review_; }
  QString reviewCountsText() const;
  // Export: the graph view as SVG / PNG (by suffix), the graph as JSON / GraphML / DOT (by suffix).
  // A graph saved as JSON becomes the graph's file: its review marks are then saved beside it.
  bool exportGraphView(const QString& path);
  bool exportGraph(const QString& path);
  // The shown state's 3D scene (A at its pose, B) as glTF 2 / binary glTF / OBJ (by suffix), via assimp.
  bool exportStateScene(const QString& path);
  // Sec. 4.6: measures the CF-compliant ranges from the shown state (Step size dock, in the
  // background: the dock's finished() follows); false when the shown pose is not a contact state.
  bool measureStepSizes();
  // Puts measured steps into the generation settings (undoable).
  void applyMeasuredSteps(double angularStep, double parametricStep);
  StepSizeDock* stepSizeDock() const { return stepSizeDock_; }
  // Unsaved work: any authoring edit, a recovered project or a finished generation since the project
  // was opened or saved as a bundle. The title then carries "*".
  bool hasUnsavedChanges() const { return modified_; }
  // Before work is thrown away (quitting, opening another scene): nothing to do when there are no
  // unsaved changes; otherwise asks Save / Discard / Cancel. Save writes the open bundle (or asks where).
  // True when the caller may go on.
  bool confirmUnsavedChanges(const QString& beforeWhat);
  // The bundle the project was opened from or last saved to (Save writes there); empty for a scene.
  QString bundlePath() const { return bundlePath_; }
  void setErrorReporting(ErrorReporting mode) { errorReporting_ = mode; }
  QString lastError() const { return lastError_; }

  const SceneDocument* document() const { return doc_.get(); }
  std::shared_ptr<const ContactGraph> graph() const { return graph_; }
  bool graphIsPartial() const { return graph_ && graph_->partial; }
  QString liveCfText() const;
  StateView3D* stateView() const { return stateView_; }
  GraphView* graphView() const { return graphView_; }
  SceneDock* sceneDock() const { return sceneDock_; }
  SeedsDock* seedsDock() const { return seedsDock_; }
  StateDock* stateDock() const { return stateDock_; }
  MotionDock* motionDock() const { return motionDock_; }
  PlanDock* planDock() const { return planDock_; }
  GenerationRunner* generationRunner() const { return runner_; }
  // Seed edits and review marks; cleared when another scene or graph is shown (its edits refer to
  // the seeds and states that were shown).
  QUndoStack* undoStack() const { return undoStack_; }
  const std::vector<SeedEntry>& seeds() const { return seeds_; }

 Q_SIGNALS:
  void generationFinished();

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void createActions();
  void showGenerationSettings();
  QAction* settingToggle(const QString& text, const QString& tip, bool GenerationParameters::*setting, const QString& onText,
                         const QString& offText);
  void showRunStarted();
  void createMenus();
  void createToolBar();
  void createDocks();
  void createStatusBar();
  void connectViews();
  void restoreSettings();

  void openSceneDialog();
  void openGraphDialog();
  void importMeshDialog();
  void saveBundleDialog();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void saveScreenshotDialog();
  void exportDialog(bool picture, const QString& filter);
  void showAbout();
  void reportError(const QString& title, const QString& message);

  void setDocument(std::shared_ptr<SceneDocument> doc, std::vector<SeedEntry> seeds);
  void showShownState(const ShownState& state);
  void showMotionFrame(const Pose& pose, const QString& caption);
  void refreshPlanStates();
  void loadReviewForGraph();
  void reviewChanged(int stateId);
  void pushSeedInsert(SeedEntry entry);
  void saveReview();
  void refreshReviewViews();
  void showInitialState();
  void refreshSeeds();
  void addShownStateAsSeed();
  void addFoundSeeds(const std::vector<SampledCF>& found);
  void addTypedSeed(const QString& cfText);
  void removeSeed(int index);

  void onGenerationProgress(const GraphSnapshot& snapshot);
  void onGenerationFinished(const GraphSnapshot& snapshot);
  void onGenerationFailed(const QString& message);
  void refreshLiveGraph();
  void setGenerating(bool running);
  void updateProgressLabel(const GenerationProgress& p);
  void updateTitle();
  void setModified(bool modified);
  void saveBundleInPlace();
  ProjectSnapshot projectSnapshot() const;
  void createAutosave();
  void applyProjectSettings(const BundleContents& contents, const QString& bundle);

  std::shared_ptr<SceneDocument> doc_;
  std::vector<SeedEntry> seeds_;
  GenerationParameters parameters_;
  std::shared_ptr<const ContactGraph> graph_;
  QString graphPath_;  // the file graph_ was read from or last saved to; empty for a fresh generation
  std::unique_ptr<QTemporaryDir> bundleDir_;  // the open bundle's extracted files
  ReviewMarks review_;  // of graph_'s states
  bool reviewWritable_ = true;  // false after an unreadable sidecar: never overwrite what we could not read
  GraphSnapshot pendingSnapshot_;
  QTimer liveGraphTimer_;
  GenerationRunner* runner_;
  QUndoStack* undoStack_;
  Autosave* autosave_ = nullptr;
  bool recovering_ = false;  // opening the autosave: it must not be deleted as "another project opened"
  bool recovered_ = false;   // the shown project came from the autosave and is not saved yet
  bool modified_ = false;    // see hasUnsavedChanges()
  QString bundlePath_;
  ErrorReporting errorReporting_ = ErrorReporting::Dialog;
  QString lastError_;

  QSplitter* splitter_ = nullptr;
  StateView3D* stateView_ = nullptr;
  GraphView* graphView_ = nullptr;
  SceneDock* sceneDock_ = nullptr;
  SeedsDock* seedsDock_ = nullptr;
  StateDock* stateDock_ = nullptr;
  MotionDock* motionDock_ = nullptr;
  PlanDock* planDock_ = nullptr;
  StepSizeDock* stepSizeDock_ = nullptr;
  QLabel* cfLabel_ = nullptr;
  QLabel* progressLabel_ = nullptr;
  QLabel* reviewLabel_ = nullptr;
  QProgressBar* progressBar_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QAction* openAction_ = nullptr;
  QAction* keepContactsAction_ = nullptr;
  QAction* openGraphAction_ = nullptr;
  QAction* generateAction_ = nullptr;
  QAction* completeAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QAction* continueAction_ = nullptr;
  QAction* continueDroppingStaleAction_ = nullptr;
  QAction* multiChangeAction_ = nullptr;
  QAction* metContactsAction_ = nullptr;
  QAction* fitAction_ = nullptr;
  QAction* fitGraphAction_ = nullptr;
  QAction* screenshotAction_ = nullptr;
  QAction* quitAction_ = nullptr;
};

}  // namespace catlas::ui
