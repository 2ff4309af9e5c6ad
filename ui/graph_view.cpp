#include "graph_view.h"

#include <QComboBox>
#include <QContextMenuEvent>
#include <QMenu>
#include <QPainterPathStroker>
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
constexpr int kArcKey = 2;
constexpr double kPadding = 6;
constexpr double kArcPickWidth = 9;  // a 1 px line is too thin to hit with the mouse
constexpr int kNeighbourFilter = -2;  // the filter box's data for "Neighbours of selected" (-1: all)
const QColor kNodeFill(255, 255, 255);
const QColor kConfirmedFill(178, 230, 170);
const QColor kRejectedFill(245, 165, 160);
const QColor kMatchFill(255, 236, 130);
const QColor kSelectedPen(30, 100, 220);
const QColor kPathColour(235, 130, 0);
const QColor kArcColour(90, 90, 90);

// An arc line that is easy to click: its shape is a wide stroke around the line.
class ArcItem : public QGraphicsLineItem {
 public:
  using QGraphicsLineItem::QGraphicsLineItem;
  QPainterPath shape() const override {
    QPainterPath path(line().p1());
    path.lineTo(line().p2());
    QPainterPathStroker stroker;
    stroker.setWidth(kArcPickWidth);
    return stroker.createStroke(path);
  }
  QRectF boundingRect() const override { return shape().boundingRect(); }
};

QColor statusFill(ReviewStatus s) {
  switch (s) {
    case ReviewStatus::Confirmed: return kConfirmedFill;
    case ReviewStatus::Rejected: return kRejectedFill;
    case ReviewStatus::Unreviewed: break;
  }
  return kNodeFill;
}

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

// The state (or arc) under a viewport position: nodes first, as they are drawn over the arcs.
static std::pair<int, int> hitAt(const QGraphicsView& view, const QPoint& at) {
  int arc = -1;
  for (QGraphicsItem* top : view.items(at))
    for (QGraphicsItem* item = top; item; item = item->parentItem()) {
      if (!item->isVisible()) break;
      if (item->data(kStateIdKey).isValid()) return {item->data(kStateIdKey).toInt(), -1};
      if (arc < 0 && item->data(kArcKey).isValid()) arc = item->data(kArcKey).toInt();
    }
  return {-1, arc};
}

void GraphCanvas::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) {
    const auto [state, arc] = hitAt(*this, e->position().toPoint());
    if (state >= 0) Q_EMIT nodeClicked(state);
    else if (arc >= 0) Q_EMIT arcClicked(arc);
  }
  QGraphicsView::mousePressEvent(e);
}

void GraphCanvas::contextMenuEvent(QContextMenuEvent* e) {
  const int state = hitAt(*this, e->pos()).first;
  if (state >= 0) Q_EMIT nodeContextMenuRequested(state, e->globalPos());
}

GraphView::GraphView(QWidget* parent)
    : QWidget(parent), scene_(new QGraphicsScene(this)), canvas_(new GraphCanvas(scene_, this)),
      engineBox_(new QComboBox(this)), searchBox_(new QLineEdit(this)), statusBox_(new QComboBox(this)),
      infoLabel_(new QLabel(this)) {
  engineBox_->addItems(layoutEngines());
  statusBox_->setToolTip(tr("Show only states with this review status"));
  statusBox_->addItem(tr("All states"), -1);
  for (ReviewStatus st : {ReviewStatus::Unreviewed, ReviewStatus::Confirmed, ReviewStatus::Rejected})
    statusBox_->addItem(reviewStatusName(st), int(st));
  statusBox_->addItem(tr("Neighbours of selected"), kNeighbourFilter);
  engineBox_->setToolTip(tr("Graphviz layout engine"));
  searchBox_->setPlaceholderText(tr("Search element, e.g. fB0"));
  searchBox_->setClearButtonEnabled(true);
  searchBox_->setMinimumWidth(110);
  auto* fit = new QToolButton(this);
  fit->setText(tr("Fit"));
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Layout:"), this));
  bar->addWidget(engineBox_);
  bar->addWidget(searchBox_, 1);
  bar->addWidget(statusBox_);
  bar->addWidget(fit);
  bar->addWidget(infoLabel_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(bar);
  layout->addWidget(canvas_, 1);
  connect(engineBox_, &QComboBox::currentTextChanged, this, [this] { rebuildScene(); });
  connect(searchBox_, &QLineEdit::textChanged, this, [this] { styleNodes(); });
  connect(fit, &QToolButton::clicked, this, &GraphView::fitGraph);
  connect(statusBox_, &QComboBox::currentIndexChanged, this, [this] { styleNodes(); });
  connect(canvas_, &GraphCanvas::nodeClicked, this, &GraphView::onNodeClicked);
  connect(canvas_, &GraphCanvas::arcClicked, this, &GraphView::onArcClicked);
  connect(canvas_, &GraphCanvas::nodeContextMenuRequested, this, &GraphView::showNodeMenu);
}

void GraphView::setDocument(std::shared_ptr<const SceneDocument> doc) {
  doc_ = std::move(doc);
  graph_.reset();
  selectedState_ = -1;
  statuses_.clear();
  canvas_->resetUserZoom();
  rebuildScene();
}

void GraphView::setGraph(std::shared_ptr<const ContactGraph> graph) {
  if (graph != graph_) {  // a new graph: the old one's selection and path mean nothing in it
    selectedArc_ = -1;
    pathStates_.clear();
    pathArcs_.clear();
  }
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
  arcs_.clear();
  cfTexts_.clear();
  layoutMessage_.clear();
  infoLabel_->clear();
  if (!doc_ || !graph_) return;
  const std::vector<QSizeF> sizes = labelSizes();
  std::vector<std::pair<int, int>> arcs;
  for (const GraphArc& a : graph_->arcs) arcs.emplace_back(a.from, a.to);
  const QString engine = engineForSize(layoutEngine(), sizes.size(), arcs.size());
  if (engine != layoutEngine())
    layoutMessage_ = tr("laid out with %1: %2 takes minutes above %3 states or %4 arcs")
                         .arg(engine, layoutEngine())
                         .arg(kDotMaxStates)
                         .arg(kDotMaxArcs);
  GraphLayout layout = layoutGraph(sizes, arcs, engine);
  if (!layout.ok) {
    layoutMessage_ = layout.message;
    layout = gridLayout(sizes);
  }
  addArcs(layout.centres);
  addNodes(layout.centres, sizes);
  scene_->setSceneRect(scene_->itemsBoundingRect().adjusted(-20, -20, 20, 20));
  infoLabel_->setText(tr("%1 states, %2 arcs%3%4")
                          .arg(graph_->states.size())
                          .arg(graph_->arcs.size())
                          .arg(graph_->partial ? tr(" (partial)") : QString())
                          .arg(layoutMessage_.isEmpty() ? QString() : QStringLiteral("; ") + layoutMessage_));
  styleNodes();
  if (!canvas_->userZoomed()) fitGraph();
}

void GraphView::addArcs(const std::vector<QPointF>& centres) {
  for (size_t i = 0; i < graph_->arcs.size(); ++i) {
    const GraphArc& a = graph_->arcs[i];
    if (a.from < 0 || a.to < 0 || size_t(a.from) >= centres.size() || size_t(a.to) >= centres.size()) continue;
    auto* line = new ArcItem(QLineF(centres[size_t(a.from)], centres[size_t(a.to)]));
    scene_->addItem(line);
    line->setZValue(-1);
    line->setData(kArcKey, int(i));
    const QString found = a.search.empty() ? QString() : tr(", found by the %1 search").arg(QString::fromStdString(a.search));
    line->setToolTip(tr("arc %1: state %2 \u2192 state %3\n%4 (%5 poses%6)\nclick to play its motion")
                         .arg(i).arg(a.from).arg(a.to).arg(QString::fromStdString(a.motion)).arg(a.poses.size()).arg(found));
    arcs_[int(i)] = line;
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

std::optional<ReviewStatus> GraphView::statusFilter() const {
  const int v = statusBox_->currentData().toInt();
  return v < 0 ? std::nullopt : std::optional<ReviewStatus>(ReviewStatus(v));
}

void GraphView::setNeighbourFilter(bool on) {
  statusBox_->setCurrentIndex(on ? statusBox_->findData(kNeighbourFilter) : 0);
}

bool GraphView::neighbourFilter() const { return statusBox_->currentData().toInt() == kNeighbourFilter; }

// The selected state and the states an arc joins it to (in either direction).
std::set<int> GraphView::neighbourhood() const {
  std::set<int> ids;
  if (selectedState_ < 0 || !graph_) return ids;
  ids.insert(selectedState_);
  for (const GraphArc& a : graph_->arcs) {
    if (a.from == selectedState_) ids.insert(a.to);
    if (a.to == selectedState_) ids.insert(a.from);
  }
  return ids;
}

void GraphView::setStatusFilter(std::optional<ReviewStatus> status) {
  statusBox_->setCurrentIndex(std::max(0, statusBox_->findData(status ? int(*status) : -1)));
}

bool GraphView::isStateShown(int stateId) const {
  auto it = nodes_.find(stateId);
  return it != nodes_.end() && it->second->isVisible();
}

QColor GraphView::nodeFill(int stateId) const {
  auto it = nodes_.find(stateId);
  return it == nodes_.end() ? QColor() : it->second->brush().color();
}

QColor GraphView::arcColour(int arcIndex) const {
  auto it = arcs_.find(arcIndex);
  return it == arcs_.end() ? QColor() : it->second->pen().color();
}

void GraphView::setReviewStatuses(const std::map<int, ReviewStatus>& statuses) {
  statuses_ = statuses;
  styleNodes();
}

void GraphView::styleNodes() {
  const bool searching = !searchBox_->text().trimmed().isEmpty();
  const std::vector<int> matches = matchingStates();
  const auto filter = statusFilter();
  const bool byNeighbours = neighbourFilter() && selectedState_ >= 0;
  const std::set<int> near = byNeighbours ? neighbourhood() : std::set<int>{};
  for (const auto& [id, box] : nodes_) {
    const bool match = std::find(matches.begin(), matches.end(), id) != matches.end();
    const bool seed = box->data(kSeedKey).toBool();
    const bool onPath = std::find(pathStates_.begin(), pathStates_.end(), id) != pathStates_.end();
    auto st = statuses_.find(id);
    const ReviewStatus status = st == statuses_.end() ? ReviewStatus::Unreviewed : st->second;
    // The fill shows the review status (or a search match); the outline shows selection and path.
    const QColor pen = id == selectedState_ ? kSelectedPen : onPath ? kPathColour : QColor(40, 40, 40);
    box->setPen(QPen(pen, seed || id == selectedState_ || onPath ? 3.2 : 1.1));
    box->setBrush((searching && match) ? kMatchFill : statusFill(status));
    box->setOpacity(searching && !match ? 0.3 : 1.0);
    box->setVisible(byNeighbours ? near.count(id) > 0 : (!filter || *filter == status));
  }
  styleArcs();
  if (neighbourFilter()) {
    infoLabel_->setText(byNeighbours ? tr("state %1 and its %2 neighbours").arg(selectedState_).arg(near.size() - 1)
                                     : tr("select a state to show its neighbours"));
  } else if (filter) {
    int shown = 0;
    for (const auto& [id, box] : nodes_) shown += box->isVisible() ? 1 : 0;
    infoLabel_->setText(tr("%1 of %2 states %3").arg(shown).arg(nodes_.size()).arg(reviewStatusName(*filter)));
  } else if (searching) {
    infoLabel_->setText(tr("%1 of %2 states match").arg(matches.size()).arg(nodes_.size()));
  }
}

void GraphView::styleArcs() {
  for (const auto& [index, line] : arcs_) {
    const GraphArc& a = graph_->arcs[size_t(index)];
    const bool onPath = std::find(pathArcs_.begin(), pathArcs_.end(), index) != pathArcs_.end();
    const QColor colour = index == selectedArc_ ? kSelectedPen : onPath ? kPathColour : kArcColour;
    line->setPen(QPen(colour, index == selectedArc_ || onPath ? 3.5 : 1.2));
    line->setVisible(isStateShown(a.from) && isStateShown(a.to));
  }
}

void GraphView::highlightState(int stateId) {
  selectedState_ = stateId;
  styleNodes();
  if (auto it = nodes_.find(stateId); it != nodes_.end()) canvas_->ensureVisible(it->second);
}

void GraphView::highlightArc(int arcIndex) {
  selectedArc_ = arcIndex;
  styleArcs();
}

void GraphView::setPath(const std::vector<int>& states, const std::vector<int>& arcs) {
  pathStates_ = states;
  pathArcs_ = arcs;
  styleNodes();
}

void GraphView::onNodeClicked(int stateId) {
  highlightState(stateId);
  Q_EMIT stateSelected(stateId);
}

void GraphView::onArcClicked(int arcIndex) {
  highlightArc(arcIndex);
  Q_EMIT arcSelected(arcIndex);
}

void GraphView::showNodeMenu(int stateId, const QPoint& globalPosition) {
  QMenu menu(this);
  menu.addAction(tr("Show state %1").arg(stateId), this, [this, stateId] { onNodeClicked(stateId); });
  menu.addSeparator();
  menu.addAction(tr("Plan from here (start)"), this, [this, stateId] { Q_EMIT planStartRequested(stateId); });
  menu.addAction(tr("Plan to here (goal)"), this, [this, stateId] { Q_EMIT planGoalRequested(stateId); });
  menu.exec(globalPosition);
}

QPoint GraphView::nodeViewportPosition(int stateId) const {
  auto it = nodes_.find(stateId);
  if (it == nodes_.end()) return {-1, -1};
  return canvas_->mapFromScene(it->second->sceneBoundingRect().center());
}

QPoint GraphView::arcViewportPosition(int arcIndex) const {
  auto it = arcs_.find(arcIndex);
  if (it == arcs_.end()) return {-1, -1};
  const QLineF line = it->second->line();
  // From the middle outwards, the first point of the line that no node covers.
  for (double d = 0; d <= 0.5; d += 0.02)
    for (double t : {0.5 - d, 0.5 + d}) {
      const QPointF p = line.pointAt(t);
      bool covered = false;
      for (const auto& [id, box] : nodes_) covered = covered || box->sceneBoundingRect().adjusted(-3, -3, 3, 3).contains(p);
      if (!covered) return canvas_->mapFromScene(p);
    }
  return {-1, -1};
}

void GraphView::fitGraph() {
  canvas_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
  // Never magnify a small graph beyond its natural size.
  if (canvas_->transform().m11() > 1.0) canvas_->setTransform(QTransform());
  canvas_->centerOn(scene_->sceneRect().center());
}

}  // namespace catlas::ui
