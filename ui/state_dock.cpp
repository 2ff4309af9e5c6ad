#include "state_dock.h"

#include <QHeaderView>
#include <QStringList>
#include <QTreeWidget>
#include <cmath>

#include "cf_labels.h"

namespace catlas::ui {
namespace {

// Rounding noise (1e-12 where the value is 0) would hide the numbers that matter.
QString number(double x) { return QString::number(std::abs(x) < 1e-9 ? 0.0 : x, 'g', 6); }

QString vectorText(const Vec3& v) {
  return QStringLiteral("(%1, %2, %3)").arg(number(v.x()), number(v.y()), number(v.z()));
}

QString poseText(const Pose& pose) {
  QStringList parts;
  for (double x : poseToVector(pose)) parts << number(x);
  return parts.join(QLatin1Char(' '));
}

QString regionPoints(const ContactRegion& r) {
  QStringList points;
  for (const Vec3& p : r.points) points << vectorText(p);
  return points.join(QStringLiteral(" "));
}

}  // namespace

StateDock::StateDock(QWidget* parent) : QDockWidget(tr("State"), parent), tree_(new QTreeWidget(this)) {
  setObjectName(QStringLiteral("StateDock"));
  tree_->setHeaderLabels({tr("Property"), tr("Value")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  tree_->setWordWrap(true);
  setWidget(tree_);
}

void StateDock::clear() {
  tree_->clear();
  title_.clear();
  cf_.clear();
}

void StateDock::addRow(const QString& property, const QString& value) {
  auto* item = new QTreeWidgetItem(tree_, {property, value});
  item->setToolTip(1, value);
}

void StateDock::showState(const ShownState& s, const SceneDocument& doc) {
  clear();
  title_ = s.title;
  const QString live = canonicalCfText(s.analysis.cf, doc.a(), doc.b());
  cf_ = s.recordedCf ? canonicalCfText(*s.recordedCf, doc.a(), doc.b()) : live;
  addRow(tr("State"), s.title);
  addRow(tr("CF"), cf_);
  addRow(tr("CF at pose"), s.analysis.penetration ? tr("penetration, depth %1").arg(s.analysis.depth) : live);
  if (s.dof >= 0) addRow(tr("Contact DOF"), QString::number(s.dof));
  addRow(tr("Pose"), poseText(s.pose));
  addRow(tr("Translation"), vectorText(s.pose.translation()));
  addContacts(s.analysis, doc);
  tree_->expandAll();
}

void StateDock::addContacts(const Analysis& analysis, const SceneDocument& doc) {
  auto* group = new QTreeWidgetItem(tree_, {tr("Contacts"), QString::number(analysis.regions.size())});
  for (const ContactRegion& r : analysis.regions) {
    QString name = QString::fromStdString(pcText(r.pc, doc.a(), doc.b()));
    if (isEdgeEdge(r.pc)) name += r.cross ? tr(" (cross)") : tr(" (touch)");
    auto* item = new QTreeWidgetItem(group, {name, tr("normal %1").arg(vectorText(r.normal))});
    new QTreeWidgetItem(item, {tr("points"), regionPoints(r)});
  }
}

}  // namespace catlas::ui
