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

// dot's crossing minimisation grows far faster than the graph: on Example 3's states (dot -Tplain,
// nodes the size of their labels) the first 300 states and their 993 arcs took 1.3 s, 400 and 1 371
// took 48 s, 600 and 2 187 over 200 s, the complete 1 817 and 8 637 over 5 minutes, with the GUI
// frozen; sfdp lays the 1 817 out in 2.3 s. Above these sizes a choice of dot is laid out with sfdp
// instead, and the view says so (Example 2 (b), 271 states and 903 arcs, stays with dot).
constexpr size_t kDotMaxStates = 300;
constexpr size_t kDotMaxArcs = 1000;

// The engine to lay out with: `chosen`, or sfdp where dot would take minutes (see above).
QString engineForSize(const QString& chosen, size_t states, size_t arcs);

GraphLayout layoutGraph(const std::vector<QSizeF>& nodeSizes, const std::vector<std::pair<int, int>>& arcs,
                        const QString& engine);

// Nodes on a grid, for when Graphviz cannot lay out (and as the test of the fallback).
GraphLayout gridLayout(const std::vector<QSizeF>& nodeSizes);

}  // namespace catlas::ui
