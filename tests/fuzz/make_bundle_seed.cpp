// Writes a valid .catlas bundle of a sample scene (with its graph fixture when given), the seed of the
// bundle fuzzer's corpus: mutations of a real bundle reach far deeper into the reader than random bytes.
// Usage: make_bundle_seed SCENE.yaml OBJECT.yaml... -- OUT.catlas [GRAPH.json]
#include <QCoreApplication>
#include <QFile>
#include <QStringList>
#include <cstdio>

#include "project_bundle.h"

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QStringList args = app.arguments().mid(1);
  const int sep = static_cast<int>(args.indexOf("--"));
  if (sep < 1 || sep + 1 >= args.size()) {
    std::fprintf(stderr, "usage: make_bundle_seed SCENE OBJECT... -- OUT.catlas [GRAPH.json]\n");
    return 2;
  }
  const QString scene = args[0];
  const QStringList objects = args.mid(1, sep - 1);
  const QString out = args[sep + 1];
  QByteArray graph;
  if (sep + 2 < args.size()) {
    QFile g(args[sep + 2]);
    if (g.open(QIODevice::ReadOnly)) graph = g.readAll();
  }
  catlas::ui::BundleContents contents;
  QString error;
  if (!catlas::ui::collectBundle(scene, objects, graph, QByteArray(), QByteArray(), contents, &error) ||
      !catlas::ui::writeBundle(out, contents, &error)) {
    std::fprintf(stderr, "make_bundle_seed: %s\n", error.toUtf8().constData());
    return 1;
  }
  return 0;
}
