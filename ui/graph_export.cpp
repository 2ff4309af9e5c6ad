#include "graph_export.h"

#include <QBuffer>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>

#include "io/graph_json.h"
#include "scene_document.h"

namespace catlas::ui {
namespace {

constexpr double kPngScale = 2.0;  // twice the view's point size: sharp on high-DPI screens and in print

QByteArray svgOf(QGraphicsScene& scene, const QString& title) {
  const QRectF source = scene.sceneRect();
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(source.size().toSize());
  svg.setViewBox(QRectF(QPointF(0, 0), source.size()));
  svg.setTitle(title);
  svg.setDescription(QStringLiteral("Contact state graph drawn by Contact Atlas"));
  QPainter painter(&svg);
  scene.render(&painter, QRectF(QPointF(0, 0), source.size()), source);
  painter.end();
  return buffer.data();
}

QByteArray pngOf(QGraphicsScene& scene) {
  const QRectF source = scene.sceneRect();
  QImage image((source.size() * kPngScale).toSize().expandedTo(QSize(1, 1)), QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
  scene.render(&painter, QRectF(QPointF(0, 0), image.size()), source);
  painter.end();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  return bytes;
}

}  // namespace

bool saveFileAtomically(const QString& path, const QByteArray& data, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(data) != data.size() || !file.commit()) {
    *error = QStringLiteral("%1: cannot write: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

std::optional<GraphFileFormat> graphFormatForPath(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("json")) return GraphFileFormat::Json;
  if (suffix == QLatin1String("graphml")) return GraphFileFormat::GraphML;
  if (suffix == QLatin1String("dot") || suffix == QLatin1String("gv")) return GraphFileFormat::Dot;
  return std::nullopt;
}

bool exportGraphPicture(QGraphicsScene& scene, const QString& path, const QString& title, QString* error) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("svg")) return saveFileAtomically(path, svgOf(scene, title), error);
  if (suffix == QLatin1String("png")) return saveFileAtomically(path, pngOf(scene), error);
  *error = QStringLiteral("%1: the picture's name must end in .svg or .png").arg(path);
  return false;
}

bool exportGraphFile(const ContactGraph& graph, const SceneDocument& doc, const QString& path, GraphFileFormat format,
                     QString* error) {
  std::string text;
  switch (format) {
    case GraphFileFormat::Json: text = graphToJson(graph, doc.scene().name, doc.a(), doc.b()).dump(2) + "\n"; break;
    case GraphFileFormat::GraphML: text = graphToGraphML(graph, doc.a(), doc.b()); break;
    case GraphFileFormat::Dot: text = graphToDot(graph, doc.a(), doc.b()); break;
  }
  return saveFileAtomically(path, QByteArray::fromStdString(text), error);
}

}  // namespace catlas::ui
