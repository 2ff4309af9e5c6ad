#include "gui_session.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <iostream>

#include "graph_view.h"
#include "main_window.h"
#include "window_capture.h"

namespace catlas::ui {

std::optional<GuiOptions> parseGuiOptions(const QStringList& arguments, QString* error) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Contact Atlas: contact state graphs between 3D curved objects"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("scene"), QStringLiteral("Scene file (YAML) to open"), QStringLiteral("[SCENE]"));
  const QCommandLineOption graph(QStringLiteral("graph"), QStringLiteral("Show this graph file (JSON) of SCENE"),
                                 QStringLiteral("GRAPH.json"));
  const QCommandLineOption generate(QStringLiteral("generate"), QStringLiteral("Generate the graph after opening"));
  const QCommandLineOption select(QStringLiteral("select"), QStringLiteral("Show this state of the graph"), QStringLiteral("STATE_ID"));
  const QCommandLineOption neighbours(QStringLiteral("neighbours"),
                                      QStringLiteral("Show only the selected state and its neighbours in the graph"));
  const QCommandLineOption screenshot(QStringLiteral("screenshot"), QStringLiteral("Write the window to OUT.png and exit"),
                                      QStringLiteral("OUT.png"));
  const QCommandLineOption timeLimit(QStringLiteral("time-limit"),
                                     QStringLiteral("Cancel a generation running longer than SECONDS (partial graph)"),
                                     QStringLiteral("SECONDS"));
  const QCommandLineOption recover(QStringLiteral("recover"),
                                   QStringLiteral("Open the project a crashed session autosaved (instead of SCENE)"));
  const QCommandLineOption noRecover(QStringLiteral("no-recover"),
                                     QStringLiteral("Delete the autosave a crashed session left, without asking"));
  parser.addOptions({graph, generate, select, neighbours, screenshot, timeLimit, recover, noRecover});
  parser.process(arguments);  // --help / --version print and exit; unknown options print and exit(1)
  GuiOptions o;
  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1) {
    *error = QStringLiteral("at most one SCENE may be given");
    return std::nullopt;
  }
  o.scene = positional.value(0);
  o.graph = parser.value(graph);
  if (!o.graph.isEmpty() && o.scene.isEmpty()) {
    *error = QStringLiteral("--graph needs the SCENE the graph belongs to");
    return std::nullopt;
  }
  o.generate = parser.isSet(generate);
  o.screenshot = parser.value(screenshot);
  if (parser.isSet(recover) && parser.isSet(noRecover)) {
    *error = QStringLiteral("--recover and --no-recover exclude each other");
    return std::nullopt;
  }
  const QString env = qEnvironmentVariable("CATLAS_RECOVERY").trimmed().toLower();
  using Choice = MainWindow::RecoveryChoice;
  if (parser.isSet(recover)) o.recovery = Choice::Recover;
  else if (parser.isSet(noRecover)) o.recovery = Choice::Discard;
  else if (env == QLatin1String("recover")) o.recovery = Choice::Recover;
  else if (env == QLatin1String("discard")) o.recovery = Choice::Discard;
  else if (env == QLatin1String("keep")) o.recovery = Choice::Keep;
  else if (env.isEmpty() || env == QLatin1String("ask")) o.recovery = o.screenshot.isEmpty() ? Choice::Ask : Choice::Keep;
  else {
    *error = QStringLiteral("CATLAS_RECOVERY must be recover, discard, keep or ask (not '%1')").arg(env);
    return std::nullopt;
  }
  if (parser.isSet(timeLimit)) {
    bool ok = false;
    o.timeLimitSeconds = parser.value(timeLimit).toDouble(&ok);
    if (!ok || o.timeLimitSeconds <= 0) {
      *error = QStringLiteral("--time-limit needs a positive number of seconds");
      return std::nullopt;
    }
  }
  o.neighbours = parser.isSet(neighbours);
  if (parser.isSet(select)) {
    bool ok = false;
    o.select = parser.value(select).toInt(&ok);
    if (!ok || *o.select < 0) {
      *error = QStringLiteral("--select needs a state id (an integer >= 0)");
      return std::nullopt;
    }
  }
  return o;
}

void settleWindow(int milliseconds) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < milliseconds) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QCoreApplication::sendPostedEvents();
  }
}

void waitForGeneration(MainWindow& window, double timeLimitSeconds) {
  if (!window.isGenerating()) return;
  QEventLoop loop;
  QObject::connect(&window, &MainWindow::generationFinished, &loop, &QEventLoop::quit);
  QTimer limit;
  limit.setSingleShot(true);
  QObject::connect(&limit, &QTimer::timeout, &window, [&window] {
    std::cerr << "contact-atlas: time limit reached, cancelling the generation\n";
    window.cancelGeneration();
  });
  if (timeLimitSeconds > 0) limit.start(int(timeLimitSeconds * 1000));
  if (window.isGenerating()) loop.exec();
}

bool saveWindowScreenshot(MainWindow& window, const QString& path) {
  settleWindow();
  return captureWindow(&window).save(path, "PNG");
}

int applyGuiOptions(MainWindow& window, const GuiOptions& o) {
  const bool batch = !o.screenshot.isEmpty();
  if (batch) window.setErrorReporting(MainWindow::ErrorReporting::StandardError);
  const bool recovered = window.offerRecovery(o.recovery);
  if (recovered && !o.scene.isEmpty())
    std::cerr << "contact-atlas: recovered the autosaved project; " << o.scene.toStdString() << " not opened\n";
  if (!recovered && !o.scene.isEmpty() && !window.openScene(o.scene) && batch) return 2;
  if (!recovered && !o.graph.isEmpty() && window.document() && !window.openGraph(o.graph) && batch) return 2;
  if (o.generate && window.startGeneration()) {
    if (batch || o.select) waitForGeneration(window, o.timeLimitSeconds);
    else if (o.timeLimitSeconds > 0)
      QTimer::singleShot(int(o.timeLimitSeconds * 1000), &window, [&window] {
        if (window.isGenerating()) window.cancelGeneration();
      });
  }
  if (o.select && !window.selectState(*o.select))
    std::cerr << "contact-atlas: no state " << *o.select << " in the graph (use --generate)\n";
  if (o.neighbours) window.graphView()->setNeighbourFilter(true);
  if (!batch) return 0;
  if (!saveWindowScreenshot(window, o.screenshot)) {
    std::cerr << "contact-atlas: cannot write " << o.screenshot.toStdString() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace catlas::ui
