#pragma once
// Text forms of contact formations for the views: the canonical text (core) and a compact, multi-line
// label for graph nodes ("fA0-P-fB0" per line, "2× " for multiplicities, "free" for the empty CF).
#include <QString>

#include "contact/contact_formation.h"

namespace catlas::ui {

QString canonicalCfText(const ContactFormation& cf, const Object& a, const Object& b);
QString compactCfLabel(const ContactFormation& cf, const Object& a, const Object& b);

}  // namespace catlas::ui
