#include "project_io.h"

#include "io/graph_json.h"
#include "project_settings.h"

namespace catlas::ui {

bool collectProject(const ProjectSnapshot& p, BundleContents& out, QString* error) {
  const Scene& scene = *p.scene;
  QByteArray graphJson, reviewJson;
  if (p.graph) {
    graphJson = QByteArray::fromStdString(graphToJson(*p.graph, scene.name, scene.a, scene.b).dump(2));
    if (p.review && !p.review->empty()) reviewJson = p.review->toJson(QStringLiteral("graph.json"));
  }
  static const std::vector<SeedEntry> none;
  const QByteArray settings = projectSettingsToJson(p.seeds ? *p.seeds : none, p.parameters, scene.a, scene.b);
  const QStringList objects{QString::fromStdString(scene.a.sourceFile), QString::fromStdString(scene.b.sourceFile)};
  return collectBundle(QString::fromStdString(scene.file), objects, graphJson, reviewJson, settings, out, error);
}

bool writeProject(const ProjectSnapshot& project, const QString& path, QString* error) {
  BundleContents contents;
  return collectProject(project, contents, error) && writeBundle(path, contents, error);
}

}  // namespace catlas::ui
