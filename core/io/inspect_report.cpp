#include "io/inspect_report.h"

#include <sstream>

namespace catlas {

nlohmann::json inspectJson(const Object& o, const std::string& name) {
  nlohmann::json faces = nlohmann::json::array(), edges = nlohmann::json::array(), vertices = nlohmann::json::array();
  for (const Face& f : o.faces)
    faces.push_back({{"name", f.name}, {"patches", f.patches.size()}, {"planar", f.planar}, {"ruled", f.ruled},
                     {"shape", toString(f.shape)}});
  for (const Edge& e : o.edges) {
    nlohmann::json fl = nlohmann::json::array();
    for (int f : e.faces) fl.push_back(o.faces[f].name);
    nlohmann::json vl = nlohmann::json::array();
    for (int v : e.vertices)
      if (v >= 0) vl.push_back(o.vertices[v].name);
    edges.push_back({{"name", e.name}, {"straight", e.straight}, {"class", toString(e.cls)}, {"faces", fl},
                     {"vertices", vl}, {"closed", e.closed}, {"smooth", e.smooth}, {"length", e.length}});
  }
  for (const Vertex& v : o.vertices) {
    nlohmann::json el = nlohmann::json::array();
    for (int e : v.edges) el.push_back(o.edges[e].name);
    vertices.push_back({{"name", v.name}, {"class", toString(v.cls)}, {"edges", el},
                        {"position", {v.position.x(), v.position.y(), v.position.z()}}});
  }
  return {{"name", name}, {"role", o.role}, {"faces", faces}, {"edges", edges}, {"vertices", vertices}};
}

std::string inspectText(const Object& o, const std::string& name) {
  std::ostringstream os;
  os << "object " << name << " (" << o.faces.size() << " faces, " << o.edges.size() << " edges, "
     << o.vertices.size() << " vertices)\n";
  for (const Face& f : o.faces)
    os << "  " << f.name << ": " << (f.planar ? "planar" : f.ruled ? "ruled" : "curved") << ", " << toString(f.shape)
       << ", " << f.patches.size() << (f.patches.size() == 1 ? " patch" : " patches") << "\n";
  for (const Edge& e : o.edges) {
    os << "  " << e.name << ": " << (e.straight ? "straight" : "curved") << ", " << toString(e.cls) << ", between "
       << o.faces[e.faces[0]].name << " and " << o.faces[e.faces[1]].name;
    if (e.closed) os << ", closed";
    else os << ", from " << o.vertices[e.vertices[0]].name << " to " << o.vertices[e.vertices[1]].name;
    if (e.smooth) os << ", smooth (its faces meet tangentially: a contact exactly on it is a CF of its own)";
    os << "\n";
  }
  for (const Vertex& v : o.vertices) {
    os << "  " << v.name << ": " << toString(v.cls) << " at (" << v.position.x() << ", " << v.position.y() << ", "
       << v.position.z() << ")";
    if (!v.edges.empty()) {
      os << ", edges";
      for (int e : v.edges) os << " " << o.edges[e].name;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace catlas
