#pragma once
// The graph view: contact states as boxes labelled with their compact CF (full CF as tooltip), arcs
// as lines, seeds with a bold outline, laid out by Graphviz (dot / neato / sfdp), wheel zoom, drag to
// pan, a search box that highlights the states whose CF names the typed element and dims the rest.
// Clicking a state emits stateSelected(id).
#include <QGraphicsView>
#include <QWidget>
#include <map>
#include <memory>

#include "graph/contact_graph.h"
#include "scene_document.h"

class QComboBox;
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

 protected:
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;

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

  int nodeCount() const { return int(nodes_.size()); }
  QString layoutEngine() const;
  void setLayoutEngine(const QString& engine);
  void setSearchText(const QString& text);
  std::vector<int> matchingStates() const;
  QString layoutMessage() const { return layoutMessage_; }
  GraphCanvas* canvas() const { return canvas_; }
  // Where a state's node is drawn, in the canvas viewport's coordinates (for tests and tours).
  QPoint nodeViewportPosition(int stateId) const;

 public Q_SLOTS:
  void fitGraph();

 Q_SIGNALS:
  void stateSelected(int stateId);

 private:
  void rebuildScene();
  void addArcs(const std::vector<QPointF>& centres);
  void addNodes(const std::vector<QPointF>& centres, const std::vector<QSizeF>& sizes);
  std::vector<QSizeF> labelSizes() const;
  void styleNodes();
  void onNodeClicked(int stateId);

  std::shared_ptr<const SceneDocument> doc_;
  std::shared_ptr<const ContactGraph> graph_;
  QGraphicsScene* scene_;
  GraphCanvas* canvas_;
  QComboBox* engineBox_;
  QLineEdit* searchBox_;
  QLabel* infoLabel_;
  std::map<int, QGraphicsRectItem*> nodes_;  // by state id
  std::map<int, QString> cfTexts_;
  int selectedState_ = -1;
  QString layoutMessage_;
};

}  // namespace catlas::ui
