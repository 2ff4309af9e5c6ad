#include "review_marks.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace catlas::ui {
namespace {

const QString kFormat = QStringLiteral("contact-atlas-review");
constexpr int kVersion = 1;
// A mark is a few hundred bytes; anything this big is not a review file and would only eat memory.
constexpr qint64 kMaxSidecarBytes = 64LL << 20;

}  // namespace

QString reviewStatusName(ReviewStatus s) {
  switch (s) {
    case ReviewStatus::Confirmed: return QStringLiteral("confirmed");
    case ReviewStatus::Rejected: return QStringLiteral("rejected");
    case ReviewStatus::Unreviewed: break;
  }
  return QStringLiteral("unreviewed");
}

std::optional<ReviewStatus> reviewStatusFromName(const QString& name) {
  for (ReviewStatus s : {ReviewStatus::Unreviewed, ReviewStatus::Confirmed, ReviewStatus::Rejected})
    if (reviewStatusName(s) == name) return s;
  return std::nullopt;
}

ReviewMark ReviewMarks::mark(int stateId) const {
  auto it = marks_.find(stateId);
  return it == marks_.end() ? ReviewMark{} : it->second;
}

void ReviewMarks::setMark(int stateId, const ReviewMark& m) {
  if (m.isEmpty()) marks_.erase(stateId);
  else marks_[stateId] = m;
}

ReviewCounts ReviewMarks::counts(const ContactGraph& graph) const {
  ReviewCounts c;
  for (const GraphState& s : graph.states) {
    switch (status(s.id)) {
      case ReviewStatus::Confirmed: ++c.confirmed; break;
      case ReviewStatus::Rejected: ++c.rejected; break;
      case ReviewStatus::Unreviewed: ++c.unreviewed; break;
    }
  }
  return c;
}

QByteArray ReviewMarks::toJson(const QString& graphFileName) const {
  QJsonArray list;
  for (const auto& [id, m] : marks_)
    list.append(QJsonObject{{QStringLiteral("state"), id},
                            {QStringLiteral("cf"), m.cf},
                            {QStringLiteral("status"), reviewStatusName(m.status)},
                            {QStringLiteral("note"), m.note}});
  const QJsonObject root{{QStringLiteral("format"), kFormat},
                         {QStringLiteral("version"), kVersion},
                         {QStringLiteral("graph"), graphFileName},
                         {QStringLiteral("marks"), list}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

bool ReviewMarks::fromJson(const QByteArray& data, const QString& file, const std::map<int, QString>& cfOfState,
                           QString* error, QStringList* dropped) {
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(data, &parseError);
  if (doc.isNull()) {
    *error = QStringLiteral("%1: JSON syntax error at byte %2: %3").arg(file).arg(parseError.offset).arg(parseError.errorString());
    return false;
  }
  const QJsonObject root = doc.object();
  if (root.value(QStringLiteral("format")).toString() != kFormat || !root.value(QStringLiteral("marks")).isArray()) {
    *error = QStringLiteral("%1: not a review file (needs \"format\": \"%2\" and a \"marks\" list)").arg(file, kFormat);
    return false;
  }
  std::map<int, ReviewMark> read;
  for (const QJsonValue& v : root.value(QStringLiteral("marks")).toArray()) {
    const QJsonObject o = v.toObject();
    const int id = o.value(QStringLiteral("state")).toInt(-1);
    const auto status = reviewStatusFromName(o.value(QStringLiteral("status")).toString());
    if (id < 0 || !status) {
      *error = QStringLiteral("%1: mark %2: needs a state id and a status (confirmed, rejected, unreviewed)")
                   .arg(file).arg(read.size());
      return false;
    }
    const ReviewMark m{*status, o.value(QStringLiteral("note")).toString(), o.value(QStringLiteral("cf")).toString()};
    auto state = cfOfState.find(id);
    if (state == cfOfState.end()) dropped->append(QStringLiteral("state %1: not in the graph").arg(id));
    else if (state->second != m.cf) dropped->append(QStringLiteral("state %1: marked as %2, now %3").arg(id).arg(m.cf, state->second));
    else read[id] = m;
  }
  marks_ = std::move(read);
  return true;
}

QString reviewSidecarPath(const QString& graphPath) {
  if (graphPath.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
    return graphPath.left(graphPath.size() - 5) + QStringLiteral(".review.json");
  return graphPath + QStringLiteral(".review.json");
}

bool saveReviewMarks(const ReviewMarks& marks, const QString& sidecarPath, const QString& graphFileName, QString* error) {
  QSaveFile file(sidecarPath);  // temporary file, renamed over the target on commit
  if (!file.open(QIODevice::WriteOnly) || file.write(marks.toJson(graphFileName)) < 0 || !file.commit()) {
    *error = QStringLiteral("%1: cannot write: %2").arg(sidecarPath, file.errorString());
    return false;
  }
  return true;
}

bool loadReviewMarks(ReviewMarks& marks, const QString& sidecarPath, const std::map<int, QString>& cfOfState,
                     QString* error, QStringList* dropped) {
  marks.clear();
  if (!QFileInfo::exists(sidecarPath)) return true;
  QFile file(sidecarPath);
  if (file.size() > kMaxSidecarBytes) {
    *error = QStringLiteral("%1: %2 bytes is too large for a review file").arg(sidecarPath).arg(file.size());
    return false;
  }
  if (!file.open(QIODevice::ReadOnly)) {
    *error = QStringLiteral("%1: cannot read: %2").arg(sidecarPath, file.errorString());
    return false;
  }
  return marks.fromJson(file.readAll(), sidecarPath, cfOfState, error, dropped);
}

}  // namespace catlas::ui
