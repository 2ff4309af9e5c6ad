#include "contact/principal_contact.h"

namespace catlas {

const char* toString(ContactType t) {
  switch (t) {
    case ContactType::Point: return "P";
    case ContactType::Line: return "L";
    case ContactType::Plane: return "PL";
  }
  return "?";
}

std::optional<ContactType> parseContactType(std::string_view text) {
  for (ContactType t : {ContactType::Point, ContactType::Line, ContactType::Plane})
    if (text == toString(t)) return t;
  return std::nullopt;
}

const char* toString(EdgeEdgeMode m) {
  switch (m) {
    case EdgeEdgeMode::Touch: return "touch";
    case EdgeEdgeMode::Cross: return "cross";
  }
  return "?";
}

bool isEdgeEdge(const PrincipalContact& pc) {
  return pc.a.kind == ElementKind::Edge && pc.b.kind == ElementKind::Edge;
}

std::string pcText(const PrincipalContact& pc, const Object& a, const Object& b) {
  return a.elementName(pc.a) + "-" + toString(pc.type) + "-" + b.elementName(pc.b);
}

}  // namespace catlas
