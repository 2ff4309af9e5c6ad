#include "scene_dock.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QTreeWidget>
#include <algorithm>
#include <cctype>
#include <string>

namespace catlas::ui {
namespace {

constexpr int kDescriptionRole = Qt::UserRole + 1;

QString elementClass(const Object& o, const ElementRef& r) {
  switch (r.kind) {
    case ElementKind::Face: {
      const Face& f = o.faces[size_t(r.index)];
      return QStringLiteral("%1, %2").arg(QLatin1String(f.planar ? "planar" : f.ruled ? "ruled" : "curved"),
                                          QLatin1String(toString(f.shape)));
    }
    case ElementKind::Edge: {
      const Edge& e = o.edges[size_t(r.index)];
      return QStringLiteral("%1, %2").arg(QLatin1String(e.straight ? "straight" : "curved"), QLatin1String(toString(e.cls)));
    }
    case ElementKind::Vertex: return QLatin1String(toString(o.vertices[size_t(r.index)].cls));
  }
  return {};
}

// Element names are a prefix and a number ("eB10"): sort by prefix, then by the number's value.
std::pair<std::string, long> nameKey(const std::string& name) {
  size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  const long number = digits < name.size() ? std::stol(name.substr(digits)) : -1;
  return {name.substr(0, digits), number};
}

// fA2 before fA10, whatever the derivation order of the indices.
std::vector<ElementRef> elementsByName(const Object& o, ElementKind kind, int count) {
  std::vector<ElementRef> refs;
  for (int i = 0; i < count; ++i) refs.push_back({kind, i});
  std::sort(refs.begin(), refs.end(), [&](const ElementRef& x, const ElementRef& y) {
    return nameKey(o.elementName(x)) < nameKey(o.elementName(y));
  });
  return refs;
}

void addGroup(QTreeWidgetItem* parent, const Object& o, ElementKind kind, int count, const QString& title) {
  auto* group = new QTreeWidgetItem(parent, {QStringLiteral("%1 (%2)").arg(title).arg(count)});
  group->setData(0, Qt::UserRole, int(kind));
  for (const ElementRef& ref : elementsByName(o, kind, count)) {
    auto* item = new QTreeWidgetItem(group, {QString::fromStdString(o.elementName(ref)), elementClass(o, ref)});
    item->setData(0, kDescriptionRole, QString::fromStdString(describeElement(o, ref)));
    item->setToolTip(0, item->data(0, kDescriptionRole).toString());
  }
}

}  // namespace

SceneDock::SceneDock(QWidget* parent) : QDockWidget(tr("Scene"), parent), tree_(new QTreeWidget(this)) {
  setObjectName(QStringLiteral("SceneDock"));
  tree_->setHeaderLabels({tr("Element"), tr("App. A class")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  setWidget(tree_);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item && item->data(0, kDescriptionRole).isValid())
      Q_EMIT elementActivated(item->data(0, kDescriptionRole).toString());
  });
}

void SceneDock::setDocument(const SceneDocument* doc) {
  tree_->clear();
  if (!doc) return;
  addObject(doc->a(), tr("A (moving): %1").arg(QFileInfo(QString::fromStdString(doc->a().sourceFile)).fileName()));
  addObject(doc->b(), tr("B (fixed): %1").arg(QFileInfo(QString::fromStdString(doc->b().sourceFile)).fileName()));
  tree_->expandToDepth(1);
}

QTreeWidgetItem* SceneDock::addObject(const Object& o, const QString& title) {
  auto* top = new QTreeWidgetItem(tree_, {title});
  addGroup(top, o, ElementKind::Face, int(o.faces.size()), tr("Faces"));
  addGroup(top, o, ElementKind::Edge, int(o.edges.size()), tr("Edges"));
  addGroup(top, o, ElementKind::Vertex, int(o.vertices.size()), tr("Vertices"));
  return top;
}

QTreeWidgetItem* SceneDock::groupOf(bool ofA, ElementKind kind) const {
  QTreeWidgetItem* top = tree_->topLevelItem(ofA ? 0 : 1);
  if (!top) return nullptr;
  for (int i = 0; i < top->childCount(); ++i)
    if (top->child(i)->data(0, Qt::UserRole).toInt() == int(kind)) return top->child(i);
  return nullptr;
}

QStringList SceneDock::listedElements(bool ofA, ElementKind kind) const {
  QStringList names;
  if (QTreeWidgetItem* group = groupOf(ofA, kind))
    for (int i = 0; i < group->childCount(); ++i) names << group->child(i)->text(0);
  return names;
}

}  // namespace catlas::ui
