#include "graph_layout.h"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <QStringList>
#include <algorithm>
#include <cmath>
#include <string>

namespace catlas::ui {
namespace {

constexpr double kPointsPerInch = 72.0;

GVC_t* graphvizContext() {
  static GVC_t* context = [] {
    agseterr(AGERR);  // warnings off; errors still reach stderr
    return gvContext();
  }();
  return context;
}

void setAttribute(void* object, const char* name, const std::string& value) {
  agsafeset(object, const_cast<char*>(name), const_cast<char*>(value.c_str()), const_cast<char*>(""));
}

std::string inches(double points) { return std::to_string(points / kPointsPerInch); }

Agraph_t* buildGraph(const std::vector<QSizeF>& sizes, const std::vector<std::pair<int, int>>& arcs,
                     std::vector<Agnode_t*>& nodes) {
  Agraph_t* g = agopen(const_cast<char*>("states"), Agundirected, nullptr);
  setAttribute(g, "overlap", "prism");
  setAttribute(g, "nodesep", "0.25");
  setAttribute(g, "ranksep", "0.45");
  for (size_t i = 0; i < sizes.size(); ++i) {
    Agnode_t* n = agnode(g, const_cast<char*>(std::to_string(i).c_str()), 1);
    setAttribute(n, "shape", "box");
    setAttribute(n, "fixedsize", "true");
    setAttribute(n, "label", "");
    setAttribute(n, "width", inches(sizes[i].width()));
    setAttribute(n, "height", inches(sizes[i].height()));
    nodes.push_back(n);
  }
  for (const auto& [from, to] : arcs)
    if (from >= 0 && to >= 0 && size_t(from) < nodes.size() && size_t(to) < nodes.size())
      agedge(g, nodes[size_t(from)], nodes[size_t(to)], nullptr, 1);
  return g;
}

GraphLayout readPositions(Agraph_t* g, const std::vector<Agnode_t*>& nodes) {
  GraphLayout layout;
  const boxf bb = GD_bb(g);
  for (Agnode_t* n : nodes) layout.centres.emplace_back(ND_coord(n).x, bb.UR.y - ND_coord(n).y);
  layout.bounds = QRectF(QPointF(bb.LL.x, 0), QPointF(bb.UR.x, bb.UR.y - bb.LL.y));
  layout.ok = true;
  return layout;
}

}  // namespace

QStringList layoutEngines() { return {QStringLiteral("dot"), QStringLiteral("neato"), QStringLiteral("sfdp")}; }

QString engineForSize(const QString& chosen, size_t states, size_t arcs) {
  if (chosen == QStringLiteral("dot") && (states > kDotMaxStates || arcs > kDotMaxArcs)) return QStringLiteral("sfdp");
  return chosen;
}

GraphLayout layoutGraph(const std::vector<QSizeF>& nodeSizes, const std::vector<std::pair<int, int>>& arcs,
                        const QString& engine) {
  if (nodeSizes.empty()) return {true, {}, {}, {}};
  GVC_t* gvc = graphvizContext();
  if (!gvc) return {false, QStringLiteral("Graphviz context could not be created"), {}, {}};
  std::vector<Agnode_t*> nodes;
  Agraph_t* g = buildGraph(nodeSizes, arcs, nodes);
  GraphLayout layout;
  if (gvLayout(gvc, g, engine.toStdString().c_str()) == 0) {
    layout = readPositions(g, nodes);
    gvFreeLayout(gvc, g);
  } else {
    layout.message = QStringLiteral("Graphviz layout '%1' failed").arg(engine);
  }
  agclose(g);
  return layout;
}

GraphLayout gridLayout(const std::vector<QSizeF>& nodeSizes) {
  GraphLayout layout;
  const int columns = std::max(1, int(std::ceil(std::sqrt(double(nodeSizes.size())))));
  double cellW = 0, cellH = 0;
  for (const QSizeF& s : nodeSizes) {
    cellW = std::max(cellW, s.width() + 20);
    cellH = std::max(cellH, s.height() + 20);
  }
  for (size_t i = 0; i < nodeSizes.size(); ++i)
    layout.centres.emplace_back((double(i % size_t(columns)) + 0.5) * cellW, (double(i / size_t(columns)) + 0.5) * cellH);
  layout.bounds = QRectF(0, 0, columns * cellW, std::ceil(double(nodeSizes.size()) / columns) * cellH);
  layout.ok = true;
  return layout;
}

}  // namespace catlas::ui
