#include "graph_view.h"

#include <QComboBox>
#include <QFontMetricsF>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "cf_labels.h"
#include "graph_layout.h"

namespace catlas::ui {
namespace {

constexpr int kStateIdKey = 0;
constexpr int kSeedKey = 1;
constexpr double kPadding = 6;
const QColor kNodeFill(255, 255, 255);
const QColor kSelectedFill(170, 225, 170);
const QColor kMatchFill(255, 236, 130);

QFont nodeFont() {
  QFont f;
  f.setPointSizeF(8.5);
  return f;
}

}  // namespace

GraphCanvas::GraphCanvas(QGraphicsScene* scene, QWidget* parent) : QGraphicsView(scene, parent) {
  setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
  setDragMode(QGraphicsView::ScrollHandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setBackgroundBrush(QColor(250, 250, 248));
}

void GraphCanvas::wheelEvent(QWheelEvent* e) {
  const double factor = std::pow(1.2, e->angleDelta().y() / 120.0);
  scale(factor, factor);
  userZoomed_ = true;
}

void GraphCanvas::mousePressEvent(QMouseEvent* e) {
  for (QGraphicsItem* item = itemAt(e->position().toPoint()); item; item = item->parentItem())
    if (item->data(kStateIdKey).isValid()) {
      Q_EMIT nodeClicked(item->data(kStateIdKey).toInt());
      break;
    }
  QGraphicsView::mousePressEvent(e);
}

GraphView::GraphView(QWidget* parent)
    : QWidget(parent), scene_(new QGraphicsScene(this)), canvas_(new GraphCanvas(scene_, this)),
      engineBox_(new QComboBox(this)), searchBox_(new QLineEdit(this)), infoLabel_(new QLabel(this)) {
  engineBox_->addItems(layoutEngines());
  engineBox_->setToolTip(tr("Graphviz layout engine"));
  searchBox_->setPlaceholderText(tr("Search element, e.g. fB0"));
  searchBox_->setClearButtonEnabled(true);
  auto* fit = new QToolButton(this);
  fit->setText(tr("Fit"));
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Layout:"), this));
  bar->addWidget(engineBox_);
  bar->addWidget(searchBox_, 1);
  bar->addWidget(fit);
  bar->addWidget(infoLabel_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(bar);
  layout->addWidget(canvas_, 1);
  connect(engineBox_, &QComboBox::currentTextChanged, this, [this] { rebuildScene(); });
  connect(searchBox_, &QLineEdit::textChanged, this, [this] { styleNodes(); });
  connect(fit, &QToolButton::clicked, this, &GraphView::fitGraph);
  connect(canvas_, &GraphCanvas::nodeClicked, this, &GraphView::onNodeClicked);
}

void GraphView::setDocument(std::shared_ptr<const SceneDocument> doc) {
  doc_ = std::move(doc);
  graph_.reset();
  selectedState_ = -1;
  canvas_->resetUserZoom();
  rebuildScene();
}

void GraphView::setGraph(std::shared_ptr<const ContactGraph> graph) {
  graph_ = std::move(graph);
  rebuildScene();
}

QString GraphView::layoutEngine() const { return engineBox_->currentText(); }
void GraphView::setLayoutEngine(const QString& engine) { engineBox_->setCurrentText(engine); }
void GraphView::setSearchText(const QString& text) { searchBox_->setText(text); }

std::vector<QSizeF> GraphView::labelSizes() const {
  const QFontMetricsF metrics(nodeFont());
  std::vector<QSizeF> sizes;
  for (const GraphState& s : graph_->states) {
    const QRectF r = metrics.boundingRect(QRectF(0, 0, 1000, 1000), 0, compactCfLabel(s.cf, doc_->a(), doc_->b()));
    sizes.emplace_back(r.width() + 2 * kPadding, r.height() + 2 * kPadding);
  }
  return sizes;
}

void GraphView::rebuildScene() {
  scene_->clear();
  nodes_.clear();
  cfTexts_.clear();
  layoutMessage_.clear();
  infoLabel_->clear();
  if (!doc_ || !graph_) return;
  const std::vector<QSizeF> sizes = labelSizes();
  std::vector<std::pair<int, int>> arcs;
  for (const GraphArc& a : graph_->arcs) arcs.emplace_back(a.from, a.to);
  GraphLayout layout = layoutGraph(sizes, arcs, layoutEngine());
  if (!layout.ok) {
    layoutMessage_ = layout.message;
    layout = gridLayout(sizes);
  }
  addArcs(layout.centres);
  addNodes(layout.centres, sizes);
  scene_->setSceneRect(scene_->itemsBoundingRect().adjusted(-20, -20, 20, 20));
  infoLabel_->setText(tr("%1 states, %2 arcs%3")
                          .arg(graph_->states.size())
                          .arg(graph_->arcs.size())
                          .arg(graph_->partial ? tr(" (partial)") : QString()));
  styleNodes();
  if (!canvas_->userZoomed()) fitGraph();
}

void GraphView::addArcs(const std::vector<QPointF>& centres) {
  const QPen pen(QColor(90, 90, 90), 1.2);
  for (const GraphArc& a : graph_->arcs) {
    if (a.from < 0 || a.to < 0 || size_t(a.from) >= centres.size() || size_t(a.to) >= centres.size()) continue;
    auto* line = scene_->addLine(QLineF(centres[size_t(a.from)], centres[size_t(a.to)]), pen);
    line->setZValue(-1);
    line->setToolTip(QString::fromStdString(a.motion));
  }
}

void GraphView::addNodes(const std::vector<QPointF>& centres, const std::vector<QSizeF>& sizes) {
  for (size_t i = 0; i < graph_->states.size() && i < centres.size(); ++i) {
    const GraphState& s = graph_->states[i];
    const QString full = canonicalCfText(s.cf, doc_->a(), doc_->b());
    auto* box = scene_->addRect(QRectF(QPointF(0, 0), sizes[i]));
    box->setPos(centres[i] - QPointF(sizes[i].width() / 2, sizes[i].height() / 2));
    box->setData(kStateIdKey, s.id);
    box->setData(kSeedKey, s.seed);
    box->setToolTip(tr("state %1%2\n%3\nDOF %4").arg(s.id).arg(s.seed ? tr(" (seed)") : QString()).arg(full).arg(s.dof));
    auto* text = new QGraphicsSimpleTextItem(compactCfLabel(s.cf, doc_->a(), doc_->b()), box);
    text->setFont(nodeFont());
    text->setPos(kPadding, kPadding);
    nodes_[s.id] = box;
    cfTexts_[s.id] = full;
  }
}

std::vector<int> GraphView::matchingStates() const {
  std::vector<int> ids;
  const QString needle = searchBox_->text().trimmed();
  for (const auto& [id, text] : cfTexts_)
    if (!needle.isEmpty() && text.contains(needle, Qt::CaseInsensitive)) ids.push_back(id);
  return ids;
}

void GraphView::styleNodes() {
  const bool searching = !searchBox_->text().trimmed().isEmpty();
  const std::vector<int> matches = matchingStates();
  for (const auto& [id, box] : nodes_) {
    const bool match = std::find(matches.begin(), matches.end(), id) != matches.end();
    const bool seed = box->data(kSeedKey).toBool();
    box->setPen(QPen(QColor(40, 40, 40), seed ? 3.2 : 1.1));
    box->setBrush(id == selectedState_ ? kSelectedFill : (searching && match) ? kMatchFill : kNodeFill);
    box->setOpacity(searching && !match ? 0.3 : 1.0);
  }
  if (searching) infoLabel_->setText(tr("%1 of %2 states match").arg(matches.size()).arg(nodes_.size()));
}

void GraphView::highlightState(int stateId) {
  selectedState_ = stateId;
  styleNodes();
  if (auto it = nodes_.find(stateId); it != nodes_.end()) canvas_->ensureVisible(it->second);
}

void GraphView::onNodeClicked(int stateId) {
  highlightState(stateId);
  Q_EMIT stateSelected(stateId);
}

QPoint GraphView::nodeViewportPosition(int stateId) const {
  auto it = nodes_.find(stateId);
  if (it == nodes_.end()) return {-1, -1};
  return canvas_->mapFromScene(it->second->sceneBoundingRect().center());
}

void GraphView::fitGraph() {
  canvas_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
  // Never magnify a small graph beyond its natural size.
  if (canvas_->transform().m11() > 1.0) canvas_->setTransform(QTransform());
  canvas_->centerOn(scene_->sceneRect().center());
}

}  // namespace catlas::ui
