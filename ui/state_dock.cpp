#include "state_dock.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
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

StateDock::StateDock(QWidget* parent)
    : QDockWidget(tr("State"), parent), tree_(new QTreeWidget), review_(new QGroupBox(tr("Hand check"))),
      reviewStatus_(new QComboBox), reviewNote_(new QLineEdit), reviewApply_(new QPushButton(tr("Apply"))) {
  setObjectName(QStringLiteral("StateDock"));
  tree_->setHeaderLabels({tr("Property"), tr("Value")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  tree_->setWordWrap(true);
  for (ReviewStatus st : {ReviewStatus::Unreviewed, ReviewStatus::Confirmed, ReviewStatus::Rejected})
    reviewStatus_->addItem(reviewStatusName(st), int(st));
  reviewNote_->setPlaceholderText(tr("note, e.g. why it was rejected"));
  auto* form = new QFormLayout(review_);
  form->addRow(tr("Status:"), reviewStatus_);
  form->addRow(tr("Note:"), reviewNote_);
  form->addRow(reviewApply_);
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tree_, 1);
  layout->addWidget(review_);
  setWidget(content);
  const auto apply = [this] {
    if (stateId_ >= 0)
      Q_EMIT reviewRequested(stateId_, ReviewStatus(reviewStatus_->currentData().toInt()), reviewNote_->text().trimmed());
  };
  connect(reviewApply_, &QPushButton::clicked, this, apply);
  connect(reviewNote_, &QLineEdit::returnPressed, this, apply);
  review_->setEnabled(false);
}

void StateDock::setReviewMark(const ReviewMark& mark) {
  reviewStatus_->setCurrentIndex(reviewStatus_->findData(int(mark.status)));
  reviewNote_->setText(mark.note);
}

void StateDock::clear() {
  tree_->clear();
  title_.clear();
  cf_.clear();
  stateId_ = -1;
  review_->setEnabled(false);
  review_->setTitle(tr("Hand check (select a graph state)"));
  setReviewMark({});
}

void StateDock::addRow(const QString& property, const QString& value) {
  auto* item = new QTreeWidgetItem(tree_, {property, value});
  item->setToolTip(1, value);
}

void StateDock::showState(const ShownState& s, const SceneDocument& doc) {
  clear();
  title_ = s.title;
  stateId_ = s.stateId;
  review_->setEnabled(s.stateId >= 0);
  if (s.stateId >= 0) review_->setTitle(tr("Hand check of state %1").arg(s.stateId));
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
