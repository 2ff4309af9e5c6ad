#pragma once
// Graph layout through Graphviz's libgvc, in-process: the nodes (with their label sizes) and arcs go
// into a cgraph graph, gvLayout places them with the chosen engine (dot, neato, sfdp), and the node
// centres are read back in Qt's coordinates (points, y down). GUI thread only: libgvc is not
// thread-safe.
#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <utility>
#include <vector>

namespace catlas::ui {

struct GraphLayout {
  bool ok = false;
  QString message;               // why not, when !ok
  std::vector<QPointF> centres;  // per node, in points
  QRectF bounds;
};

QStringList layoutEngines();  // "dot", "neato", "sfdp"

GraphLayout layoutGraph(const std::vector<QSizeF>& nodeSizes, const std::vector<std::pair<int, int>>& arcs,
                        const QString& engine);

// Nodes on a grid, for when Graphviz cannot lay out (and as the test of the fallback).
GraphLayout gridLayout(const std::vector<QSizeF>& nodeSizes);

}  // namespace catlas::ui
