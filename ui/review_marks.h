#pragma once
// Hand-checking marks of a graph's states: confirmed / rejected (unreviewed is the absence of a mark)
// with a note. Stored beside the graph in a sidecar JSON file (graph.json -> graph.review.json),
// written atomically (QSaveFile), so a crash never leaves half a file. Each mark records the state's
// CF too: a mark whose state now has another CF (the graph was regenerated) is stale and dropped on
// load, with a message, rather than silently attached to a different state.
#include <QString>
#include <QStringList>
#include <map>
#include <optional>

#include "graph/contact_graph.h"

namespace catlas::ui {

enum class ReviewStatus { Unreviewed, Confirmed, Rejected };

QString reviewStatusName(ReviewStatus s);  // "unreviewed", "confirmed", "rejected" (also the file's words)
std::optional<ReviewStatus> reviewStatusFromName(const QString& name);

struct ReviewMark {
  ReviewStatus status = ReviewStatus::Unreviewed;
  QString note;
  QString cf;  // canonical CF text of the state when it was marked
  bool operator==(const ReviewMark& o) const { return status == o.status && note == o.note && cf == o.cf; }
  bool isEmpty() const { return status == ReviewStatus::Unreviewed && note.isEmpty(); }
};

struct ReviewCounts {
  int confirmed = 0, rejected = 0, unreviewed = 0;
};

class ReviewMarks {
 public:
  ReviewMark mark(int stateId) const;  // an empty (unreviewed) mark when none is set
  ReviewStatus status(int stateId) const { return mark(stateId).status; }
  void setMark(int stateId, const ReviewMark& m);  // an empty mark removes the entry
  void clear() { marks_.clear(); }
  bool empty() const { return marks_.empty(); }
  const std::map<int, ReviewMark>& all() const { return marks_; }
  ReviewCounts counts(const ContactGraph& graph) const;  // over the graph's states

  QByteArray toJson(const QString& graphFileName) const;
  // Parses a sidecar; marks for unknown states or with another CF than cfOfState gives are dropped
  // and listed in *dropped. Returns false with *error (naming the file) on malformed JSON.
  bool fromJson(const QByteArray& data, const QString& file, const std::map<int, QString>& cfOfState,
                QString* error, QStringList* dropped);

 private:
  std::map<int, ReviewMark> marks_;
};

// graph.json -> graph.review.json (any other name: name + ".review.json").
QString reviewSidecarPath(const QString& graphPath);
// Writes the marks atomically; false with *error naming the file when it cannot.
bool saveReviewMarks(const ReviewMarks& marks, const QString& sidecarPath, const QString& graphFileName, QString* error);
// Reads a sidecar if it exists (a missing file is no error: nothing was reviewed yet).
bool loadReviewMarks(ReviewMarks& marks, const QString& sidecarPath, const std::map<int, QString>& cfOfState,
                     QString* error, QStringList* dropped);

}  // namespace catlas::ui
