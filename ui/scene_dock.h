#pragma once
// The "Scene" dock: objects A and B with their faces, edges and vertices and each element's App. A
// class (core's Object), as a tree.
#include <QDockWidget>
#include <QStringList>

#include "scene_document.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace catlas::ui {

class SceneDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit SceneDock(QWidget* parent = nullptr);
  void setDocument(const SceneDocument* doc);
  // The names listed under an object's "Faces" / "Edges" / "Vertices" group.
  QStringList listedElements(bool ofA, ElementKind kind) const;

 Q_SIGNALS:
  void elementActivated(const QString& description);

 private:
  QTreeWidgetItem* addObject(const Object& o, const QString& title);
  QTreeWidgetItem* groupOf(bool ofA, ElementKind kind) const;
  QTreeWidget* tree_;
};

}  // namespace catlas::ui
