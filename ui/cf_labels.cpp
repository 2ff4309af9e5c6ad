#include "cf_labels.h"

#include <QStringList>

namespace catlas::ui {

QString canonicalCfText(const ContactFormation& cf, const Object& a, const Object& b) {
  return QString::fromStdString(cf.text(a, b));
}

QString compactCfLabel(const ContactFormation& cf, const Object& a, const Object& b) {
  if (cf.empty()) return QStringLiteral("free");
  QStringList lines;
  for (const auto& [pc, count] : cf.entriesInTextOrder(a, b)) {
    const QString text = QString::fromStdString(pcText(pc, a, b));
    lines << (count > 1 ? QStringLiteral("%1\u00d7 %2").arg(count).arg(text) : text);
  }
  return lines.join(QLatin1Char('\n'));
}

}  // namespace catlas::ui
