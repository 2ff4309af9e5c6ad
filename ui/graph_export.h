#pragma once
// Exports: the graph view as SVG (QSvgGenerator) or PNG, and the graph as JSON / GraphML / DOT in
// core's formats (graphToJson, graphToGraphML, graphToDot). Every file is written atomically through
// QSaveFile (a temporary beside the target, renamed on success), so a failed export never leaves a
// half-written file over a good one.
#include <QString>
#include <optional>

#include "graph/contact_graph.h"

class QGraphicsScene;

namespace catlas::ui {

class SceneDocument;

enum class GraphFileFormat { Json, GraphML, Dot };

// By the file's suffix (.json, .graphml, .dot / .gv); nullopt for anything else.
std::optional<GraphFileFormat> graphFormatForPath(const QString& path);

// The graph view's scene as drawn (hidden states stay hidden) to an SVG or PNG file (by suffix).
bool exportGraphPicture(QGraphicsScene& scene, const QString& path, const QString& title, QString* error);

bool exportGraphFile(const ContactGraph& graph, const SceneDocument& doc, const QString& path, GraphFileFormat format,
                     QString* error);

// Writes bytes atomically; false with *error naming the file.
bool saveFileAtomically(const QString& path, const QByteArray& data, QString* error);

}  // namespace catlas::ui
