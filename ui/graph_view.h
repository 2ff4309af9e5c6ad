#pragma once
// The graph view: contact states as boxes labelled with their compact CF (full CF as tooltip), arcs
// as lines, seeds with a bold outline, laid out by Graphviz (dot / neato / sfdp), wheel zoom, drag to
// pan, a search box that highlights the states whose CF names the typed element and dims the rest.
// Clicking a state emits stateSelected(id), clicking an arc arcSelected(index); a state's context
// menu sets it as the start or goal of planning. Nodes are filled by review status (confirmed green,
// rejected red, unreviewed white) and can be filtered by it, or to the selected state's neighbours; a
// planned path is drawn in orange.
#include <QGraphicsView>
#include <QWidget>
#include <map>
#include <memory>
#include <set>

#include "graph/contact_graph.h"
#include "review_marks.h"
#include "scene_document.h"

class QComboBox;
class QGraphicsLineItem;
class QGraphicsRectItem;
class QGraphicsScene;
class QLabel;
class QLineEdit;

namespace catlas::ui {

// The QGraphicsView with wheel zoom and node clicks.
class GraphCanvas : public QGraphicsView {
  Q_OBJECT
 public:
  explicit GraphCanvas(QGraphicsScene* scene, QWidget* parent = nullptr);
  bool userZoomed() const { return userZoomed_; }
  void resetUserZoom() { userZoomed_ = false; }

 Q_SIGNALS:
  void nodeClicked(int stateId);
  void arcClicked(int arcIndex);
  void nodeContextMenuRequested(int stateId, const QPoint& globalPosition);

 protected:
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void contextMenuEvent(QContextMenuEvent* e) override;

 private:
  bool userZoomed_ = false;
};

class GraphView : public QWidget {
  Q_OBJECT
 public:
  explicit GraphView(QWidget* parent = nullptr);

  void setDocument(std::shared_ptr<const SceneDocument> doc);
  void setGraph(std::shared_ptr<const ContactGraph> graph);
  void highlightState(int stateId);  // marks it selected, without emitting stateSelected
  void highlightArc(int arcIndex);   // marks the arc whose motion plays (-1: none)
  // Draws a planned path (its states and arcs) in orange; empty vectors clear it.
  void setPath(const std::vector<int>& states, const std::vector<int>& arcs);
  std::vector<int> pathArcs() const { return pathArcs_; }
  void setReviewStatuses(const std::map<int, ReviewStatus>& statuses);
  // Shows only the states with this status (and the arcs between them); nullopt shows all.
  void setStatusFilter(std::optional<ReviewStatus> status);
  std::optional<ReviewStatus> statusFilter() const;
  // Shows only the selected state and the states one arc away (all states while none is selected):
  // the same box's last entry, so it replaces a status filter.
  void setNeighbourFilter(bool on);
  bool neighbourFilter() const;
  bool isStateShown(int stateId) const;
  QColor nodeFill(int stateId) const;
  QColor arcColour(int arcIndex) const;

  int nodeCount() const { return int(nodes_.size()); }
  QString layoutEngine() const;
  void setLayoutEngine(const QString& engine);
  void setSearchText(const QString& text);
  std::vector<int> matchingStates() const;
  QString layoutMessage() const { return layoutMessage_; }
  GraphCanvas* canvas() const { return canvas_; }
  // Where a state's node is drawn, in the canvas viewport's coordinates (for tests and tours).
  QPoint nodeViewportPosition(int stateId) const;
  // A point on the arc's line clear of both end nodes, in viewport coordinates ({-1,-1}: none).
  QPoint arcViewportPosition(int arcIndex) const;
  QGraphicsScene* graphicsScene() const { return scene_; }

 public Q_SLOTS:
  void fitGraph();

 Q_SIGNALS:
  void stateSelected(int stateId);
  void arcSelected(int arcIndex);
  void planStartRequested(int stateId);
  void planGoalRequested(int stateId);

 private:
  void rebuildScene();
  void addArcs(const std::vector<QPointF>& centres);
  void addNodes(const std::vector<QPointF>& centres, const std::vector<QSizeF>& sizes);
  std::vector<QSizeF> labelSizes() const;
  void styleNodes();
  void styleArcs();
  std::set<int> neighbourhood() const;
  void onNodeClicked(int stateId);
  void onArcClicked(int arcIndex);
  void showNodeMenu(int stateId, const QPoint& globalPosition);

  std::shared_ptr<const SceneDocument> doc_;
  std::shared_ptr<const ContactGraph> graph_;
  QGraphicsScene* scene_;
  GraphCanvas* canvas_;
  QComboBox* engineBox_;
  QLineEdit* searchBox_;
  QComboBox* statusBox_;
  QLabel* infoLabel_;
  std::map<int, QGraphicsRectItem*> nodes_;  // by state id
  std::map<int, QGraphicsLineItem*> arcs_;    // by arc index
  std::map<int, QString> cfTexts_;
  std::map<int, ReviewStatus> statuses_;
  std::vector<int> pathStates_, pathArcs_;
  int selectedState_ = -1;
  int selectedArc_ = -1;
  QString layoutMessage_;
};

}  // namespace catlas::ui
