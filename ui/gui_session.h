#pragma once
// The command line of contact-atlas: [SCENE|BUNDLE.catlas] [--graph GRAPH.json] [--generate] [--select STATE_ID [--neighbours]] [--screenshot OUT.png]
// [--time-limit SECONDS] [--recover | --no-recover].
// With --screenshot the window opens the scene, optionally generates (waiting for the worker),
// selects the state, writes the whole window to OUT.png and the process exits.
#include <QString>
#include <QStringList>
#include <optional>

#include "main_window.h"

namespace catlas::ui {

struct GuiOptions {
  QString scene;
  QString graph;  // a graph JSON file of SCENE to show (instead of generating one)
  bool generate = false;
  std::optional<int> select;
  bool neighbours = false;  // the graph view shows only the selected state and its neighbours
  QString screenshot;
  double timeLimitSeconds = 0;  // > 0: cancel a generation running longer (its graph is then partial)
  // The autosave a crashed session left: --recover opens it (instead of SCENE), --no-recover deletes
  // it; else $CATLAS_RECOVERY (recover, discard, keep, ask) decides; else a dialog asks, except with
  // --screenshot, which never blocks (the autosave is kept for a later start).
  MainWindow::RecoveryChoice recovery = MainWindow::RecoveryChoice::Ask;
};

// nullopt and *error for a bad value; --help / --version (and unknown options) print and exit, as
// QCommandLineParser::process does.
std::optional<GuiOptions> parseGuiOptions(const QStringList& arguments, QString* error);

// Applies the options to a shown window; returns the process exit code for batch (--screenshot) use:
// 0 done, 1 the screenshot could not be written, 2 the scene or graph could not be opened.
int applyGuiOptions(MainWindow& window, const GuiOptions& options);

// Waits (running the event loop) until a running generation finishes; with a time limit > 0 it
// cancels the run when the limit passes and waits for the partial graph.
void waitForGeneration(MainWindow& window, double timeLimitSeconds = 0);

// Lets the window lay out and paint before it is captured.
void settleWindow(int milliseconds = 250);

// Writes the window, 3D view included, to a PNG; false when it cannot be written.
bool saveWindowScreenshot(MainWindow& window, const QString& path);

}  // namespace catlas::ui
