// Robustness: a process saving a project is SIGKILLed at random moments, 100 times; the bundle left
// on disk must always open with the normal loader and hold exactly one of the versions saved (the
// last one that completed, or the one in flight if its rename had happened). The same for the
// autosave: after each kill a new session takes the (stale) lock, finds the autosave recoverable and
// opens it. The saver is bundle_save_stress (a separate process, so the kill is real).
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include "autosave.h"
#include "io/scene_file.h"
#include "io/graph_json.h"
#include "project_io.h"
#include "project_settings.h"
#include "stress_project.h"

using namespace catlas;
using namespace catlas::ui;

namespace {

constexpr int kIterations = 100;
constexpr int kMaxDelayMs = 30;  // after the first save: covers a few saves (one takes ~10 ms)

// One saver being killed over and over: the bundle mode or the autosave mode, in its own folder.
struct Lane {
  bool autosave = false;
  QTemporaryDir dir;
  QString bundle;
  int good = 0;  // the version the bundle held after the last kill
  std::unique_ptr<QProcess> saver;
  QByteArray out;
  int killedBeforeFirstSave = 0, inFlightCommitted = 0, saves = 0, leftovers = 0;
};

}  // namespace

class KillDuringSaveTests : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void bundleAndAutosaveSurviveKills();

 private:
  void startSaver(Lane& lane);
  void waitForSaver(Lane& lane, bool waitForFirstSave);
  void checkAfterKill(Lane& lane, int iteration);
  // Opens the bundle as the window does (check every entry, extract, scene, graph, settings) and
  // returns the version it holds, after comparing every entry with that version's bytes.
  int openAndIdentify(const QString& bundle, bool parseScene);
  std::unique_ptr<Scene> scene_;
  BundleContents base_;  // sphere_on_slab, its graph fixture, collected as the window collects a project
  QTemporaryDir baseDir_;
  QString baseBundle_;
};

void KillDuringSaveTests::initTestCase() {
  scene_ = std::make_unique<Scene>(loadSceneFile(CATLAS_SAMPLES_DIR "/sphere_on_slab/scene.yaml"));
  const ContactGraph graph = loadGraphFile(CATLAS_UI_FIXTURES_DIR "/sphere_on_slab.graph.json", scene_->a, scene_->b);
  std::vector<SeedEntry> seeds;
  const ReviewMarks review;
  QString error;
  QVERIFY2(collectProject({scene_.get(), &seeds, GenerationParameters{}, &graph, &review}, base_, &error), qPrintable(error));
  baseBundle_ = baseDir_.filePath(QStringLiteral("base.catlas"));
  QVERIFY(writeBundle(baseBundle_, base_, &error));
}

int KillDuringSaveTests::openAndIdentify(const QString& bundle, bool parseScene) {
  BundleContents contents;
  QString error;
  [&] { QVERIFY2(readBundle(bundle, contents, &error), qPrintable(error)); }();  // every entry checked (CRC, sizes, names)
  if (QTest::currentTestFailed()) return -1;
  QTemporaryDir dir;
  [&] { QVERIFY2(extractBundle(contents, dir.path(), &error), qPrintable(error)); }();
  const Scene& scene = *scene_;
  // The scene and object files are the same bytes in every version (compared below): parsing them
  // (130 ms) once proves those bytes open; the graph and the settings change and are read each time.
  if (parseScene) {
    const Scene parsed = loadSceneFile(QDir(dir.path()).filePath(contents.sceneEntry).toStdString());
    [&] { QCOMPARE(QString::fromStdString(parsed.name), QStringLiteral("sphere on a slab")); }();
  }
  const ContactGraph graph = loadGraphFile(QDir(dir.path()).filePath(contents.graphEntry).toStdString(), scene.a, scene.b);
  ProjectSettings settings;
  [&] {
    QCOMPARE(graph.states.size(), size_t(9));
    QVERIFY2(projectSettingsFromJson(contents.files[contents.settingsEntry], bundle, scene.a, scene.b, GenerationParameters{},
                                     settings, &error), qPrintable(error));
  }();
  if (QTest::currentTestFailed()) return -1;
  const int k = settings.parameters.N - 1000;
  const BundleContents expected = test::stressVersion(base_, k);
  [&] {
    QCOMPARE(contents.files.size(), expected.files.size());
    for (const auto& [name, bytes] : expected.files) QVERIFY2(contents.files[name] == bytes, qPrintable(name));
  }();
  return QTest::currentTestFailed() ? -1 : k;
}

void KillDuringSaveTests::startSaver(Lane& lane) {
  lane.saver = std::make_unique<QProcess>();
  lane.out.clear();
  lane.saver->start(QStringLiteral(CATLAS_STRESS_HELPER), {lane.autosave ? QStringLiteral("autosave") : QStringLiteral("bundle"),
                                                           baseBundle_, lane.dir.path(), QString::number(lane.good + 1)});
}

void KillDuringSaveTests::waitForSaver(Lane& lane, bool waitForFirstSave) {
  QVERIFY2(lane.saver->waitForStarted(5000), qPrintable(lane.saver->errorString()));
  const QByteArray until = waitForFirstSave ? "saved " : "ready\n";
  while (!lane.out.contains(until)) {
    QVERIFY2(lane.saver->waitForReadyRead(10000),
             qPrintable(QStringLiteral("saver never got going: %1").arg(QString::fromLocal8Bit(lane.saver->readAllStandardError()))));
    lane.out += lane.saver->readAllStandardOutput();
  }
}

void KillDuringSaveTests::checkAfterKill(Lane& lane, int i) {
  QVERIFY(lane.saver->waitForFinished(5000));
  QCOMPARE(lane.saver->exitStatus(), QProcess::CrashExit);  // killed, not failed (exit 1 or 3 would be a bug)
  lane.out += lane.saver->readAllStandardOutput();
  const int next = lane.good + 1;
  int lastSaved = -1;
  for (const QByteArray& line : lane.out.split('\n'))
    if (line.startsWith("saved ")) lastSaved = line.mid(6).toInt();
  if (lastSaved < 0) ++lane.killedBeforeFirstSave;
  else lane.saves += lastSaved - next + 1;
  if (lane.autosave) {  // the next session: the killed one's lock is stale, its autosave is offered
    Autosave session(lane.dir.path(), [](const QString&, QString*) { return false; });
    QVERIFY2(session.claim(), qPrintable(QStringLiteral("iteration %1: the killed saver's lock is not seen as stale").arg(i)));
    QCOMPARE(session.recoverable(QDateTime()).value_or(QString()), QFileInfo(lane.bundle).absoluteFilePath());
  }
  const int k = openAndIdentify(lane.bundle, i == 0);
  if (QTest::currentTestFailed()) {
    qWarning("iteration %d (%s): killed after 'saved %d'", i, lane.autosave ? "autosave" : "bundle", lastSaved);
    return;
  }
  // The bundle holds the last completed save, or the one in flight when its commit had happened.
  const int completed = lastSaved < 0 ? lane.good : lastSaved;
  QVERIFY2(k == completed || k == completed + 1,
           qPrintable(QStringLiteral("iteration %1: bundle holds version %2, last completed save %3").arg(i).arg(k).arg(completed)));
  if (k == completed + 1) ++lane.inFlightCommitted;
  lane.good = k;
  // A kill inside a save can leave QSaveFile's temporary (NAME.XXXXXX) beside the bundle. In the
  // autosave folder the next session removes them (it owns the folder); beside a user's bundle they
  // are left (they cannot be told from the user's own files safely) and counted.
  const QStringList left =
      QDir(lane.dir.path()).entryList({QFileInfo(lane.bundle).fileName() + QStringLiteral(".*")}, QDir::Files | QDir::Hidden);
  if (lane.autosave) QVERIFY2(left.isEmpty(), qPrintable(left.join(QLatin1Char(' '))));
  lane.leftovers = int(left.size());
}

// Both savers run at once (their start-up, about 0.2 s, overlaps), each killed at its own random moment.
void KillDuringSaveTests::bundleAndAutosaveSurviveKills() {
  std::array<Lane, 2> lanes;
  lanes[1].autosave = true;
  for (Lane& lane : lanes) {
    lane.bundle = QDir(lane.dir.path()).filePath(lane.autosave ? QStringLiteral("autosave.catlas") : QStringLiteral("project.catlas"));
    QString error;
    QVERIFY2(writeBundle(lane.bundle, test::stressVersion(base_, 0), &error), qPrintable(error));  // the good bundle before any kill
  }
  const quint32 seed = 20261214;
  QRandomGenerator random(seed);
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < kIterations; ++i) {
    // Mostly killed inside the save loop (after its first save); every fifth time as soon as it is up.
    const bool early = i % 5 == 4;
    for (Lane& lane : lanes) startSaver(lane);
    for (Lane& lane : lanes) waitForSaver(lane, !early);
    if (QTest::currentTestFailed()) return;
    for (Lane& lane : lanes) {
      QThread::usleep(random.bounded(kMaxDelayMs * 1000));
      lane.saver->kill();  // SIGKILL
    }
    for (Lane& lane : lanes) {
      checkAfterKill(lane, i);
      if (QTest::currentTestFailed()) return;
    }
  }
  for (const Lane& lane : lanes)
    qInfo("%s: %d kills (random seed %u): %d saves completed, %d kills before the first save, %d with the "
          "in-flight save already committed, %d temporaries left; the bundle opened every time",
          lane.autosave ? "autosave" : "bundle", kIterations, seed, lane.saves, lane.killedBeforeFirstSave,
          lane.inFlightCommitted, lane.leftovers);
  qInfo("%d iterations in %.1f s", kIterations, clock.elapsed() / 1000.0);
}

QTEST_GUILESS_MAIN(KillDuringSaveTests)
#include "test_kill_during_save.moc"
