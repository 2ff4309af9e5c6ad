#include "io/graph_json.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.h"
#include "io/object_file.h"

namespace catlas {
namespace {

nlohmann::json poseJson(const Pose& p) {
  const auto m = poseToRowMajor(p);
  return std::vector<double>(m.begin(), m.end());
}

Pose poseFrom(const nlohmann::json& j, const InputLocation& w) {
  if (!j.is_array() || j.size() != 16) throw InputError(w, "a pose is 16 numbers (row-major 4x4)");
  std::array<double, 16> m{};
  for (int i = 0; i < 16; ++i) {
    if (!j[i].is_number()) throw InputError(w, "pose entries must be numbers");
    m[i] = j[i].get<double>();
  }
  return poseFromRowMajor(m);
}

std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

}  // namespace

nlohmann::json graphToJson(const ContactGraph& g, const std::string& sceneName, const Object& a, const Object& b) {
  const GenerationParameters& p = g.parameters;
  nlohmann::json params = {{"angular_step", p.angularStep}, {"parametric_step", p.parametricStep},
                           {"face_parametric_steps", p.faceParametric}, {"face_angular_steps", p.faceAngular},
                           {"tolerance", p.tolerance}, {"M", p.M}, {"N", p.N}, {"threads", p.threads},
                           {"completion_samples", p.completionSamples}, {"completion_rounds", p.completionRounds},
                           {"completion_settles", p.completionSettles},
                           {"multi_change_motions", p.multiChangeMotions}, {"met_contacts", p.metContacts},
                           {"join_budget", p.joinBudget}};
  nlohmann::json states = nlohmann::json::array();
  for (const GraphState& s : g.states) {
    nlohmann::json pcs = nlohmann::json::array();
    for (const auto& [pc, n] : s.cf.entriesInTextOrder(a, b))
      pcs.push_back({{"a", a.elementName(pc.a)}, {"b", b.elementName(pc.b)}, {"type", toString(pc.type)}, {"count", n}});
    nlohmann::json contacts = nlohmann::json::array();
    for (const ContactRegion& r : s.regions) {
      nlohmann::json pts = nlohmann::json::array();
      for (const Vec3& q : r.points) pts.push_back({q.x(), q.y(), q.z()});
      contacts.push_back({{"a", a.elementName(r.pc.a)}, {"b", b.elementName(r.pc.b)}, {"type", toString(r.pc.type)}, {"points", pts}});
    }
    states.push_back({{"id", s.id}, {"cf", s.cf.text(a, b)}, {"pcs", pcs}, {"pose", poseJson(s.pose)}, {"contacts", contacts},
                      {"dof", s.dof}, {"seed", s.seed}, {"graph", s.graph}});
  }
  nlohmann::json arcs = nlohmann::json::array();
  for (const GraphArc& arc : g.arcs) {
    nlohmann::json poses = nlohmann::json::array();
    for (const Pose& q : arc.poses) poses.push_back(poseJson(q));
    nlohmann::json a = {{"from", arc.from}, {"to", arc.to}, {"motion", arc.motion}, {"poses", poses}};
    if (!arc.search.empty()) a["search"] = arc.search;
    arcs.push_back(std::move(a));
  }
  nlohmann::json apart = nlohmann::json::array();
  for (const ApartPair& p : g.apart) apart.push_back({{"a", p.a}, {"b", p.b}, {"budget", p.budget}});
  return {{"scene", sceneName},
          {"parameters", params},
          {"stats", {{"hypothesized", g.stats.hypothesized}, {"valid", g.stats.valid}, {"analyse_calls", g.stats.analyseCalls},
                     {"seconds", g.stats.seconds}, {"cancelled", g.stats.cancelled}, {"expanded", g.stats.expanded},
                     {"completion_round", g.stats.completionRound}, {"completion_rounds_done", g.stats.completionRoundsDone},
                     {"completion_rounds_samples", g.stats.completionRoundsSamples},
                     {"completion_converged", g.stats.completionConverged}, {"expand_again", g.stats.expandAgain}}},
          {"partial", g.partial},
          {"notes", g.notes},
          {"states", states},
          {"arcs", arcs},
          {"apart", apart}};
}

ContactGraph graphFromJson(const nlohmann::json& j, const Object& a, const Object& b, const std::string& file) {
  ContactGraph g;
  InputLocation w{file, 0, "graph", ""};
  if (!j.is_object() || !j.contains("states") || !j["states"].is_array())
    throw InputError(w, "a graph file is an object with a 'states' list");
  const nlohmann::json& params = j.value("parameters", nlohmann::json::object());
  g.parameters.angularStep = params.value("angular_step", g.parameters.angularStep);
  g.parameters.parametricStep = params.value("parametric_step", g.parameters.parametricStep);
  g.parameters.tolerance = params.value("tolerance", g.parameters.tolerance);
  g.parameters.M = params.value("M", g.parameters.M);
  g.parameters.N = params.value("N", g.parameters.N);
  g.parameters.completionSamples = params.value("completion_samples", g.parameters.completionSamples);
  g.parameters.completionRounds = params.value("completion_rounds", g.parameters.completionRounds);
  g.parameters.completionSettles = params.value("completion_settles", 0);
  g.parameters.multiChangeMotions = params.value("multi_change_motions", g.parameters.multiChangeMotions);
  g.parameters.metContacts = params.value("met_contacts", g.parameters.metContacts);
  g.parameters.joinBudget = params.value("join_budget", g.parameters.joinBudget);
  g.parameters.faceParametric = params.value("face_parametric_steps", g.parameters.faceParametric);
  g.parameters.faceAngular = params.value("face_angular_steps", g.parameters.faceAngular);
  g.partial = j.value("partial", false);
  // Kept so that a resumed graph still says what earlier runs did (completion rounds, dropped states).
  const nlohmann::json& notes = j.value("notes", nlohmann::json::array());
  if (!notes.is_array()) throw InputError({file, 0, "notes", ""}, "notes must be a list of texts");
  for (const nlohmann::json& n : notes) {
    if (!n.is_string()) throw InputError({file, 0, "notes", ""}, "notes must be a list of texts");
    g.notes.push_back(n.get<std::string>());
  }
  for (const nlohmann::json& s : j["states"]) {
    GraphState st;
    st.id = s.value("id", int(g.states.size()));
    w.element = "state " + std::to_string(st.id);
    if (st.id != int(g.states.size())) throw InputError(w, "state ids must run 0, 1, 2, ... in order");
    if (!s.contains("cf") || !s["cf"].is_string()) throw InputError(w, "a state needs its 'cf' text");
    InputLocation cfw = w;
    try {
      st.cf = parseContactFormation(s["cf"].get<std::string>(), a, b);
    } catch (const InputError& e) {
      throw InputError(w, e.message());
    }
    st.pose = poseFrom(s.value("pose", nlohmann::json()), w);
    st.dof = s.value("dof", 0);
    st.seed = s.value("seed", false);
    st.graph = s.value("graph", 0);
    g.states.push_back(st);
  }
  for (const nlohmann::json& arc : j.value("arcs", nlohmann::json::array())) {
    GraphArc ga;
    ga.from = arc.value("from", -1);
    ga.to = arc.value("to", -1);
    w.element = "arc " + std::to_string(g.arcs.size());
    if (ga.from < 0 || ga.to < 0 || ga.from >= int(g.states.size()) || ga.to >= int(g.states.size()))
      throw InputError(w, "arc ends must be state ids");
    ga.motion = arc.value("motion", "");
    ga.search = arc.value("search", "");
    for (const nlohmann::json& q : arc.value("poses", nlohmann::json::array())) ga.poses.push_back(poseFrom(q, w));
    g.arcs.push_back(ga);
  }
  for (const nlohmann::json& p : j.value("apart", nlohmann::json::array())) {
    w.element = "apart " + std::to_string(g.apart.size());
    if (!p.is_object()) throw InputError(w, "an apart pair is {\"a\": id, \"b\": id, \"budget\": steps}");
    const ApartPair ap{p.value("a", -1), p.value("b", -1), p.value("budget", 0)};
    if (ap.a < 0 || ap.b < 0 || ap.a >= int(g.states.size()) || ap.b >= int(g.states.size()) || ap.a == ap.b)
      throw InputError(w, "an apart pair names two different state ids");
    g.noteApart(ap.a, ap.b, ap.budget);
  }
  const nlohmann::json& st = j.value("stats", nlohmann::json::object());
  g.stats.hypothesized = st.value("hypothesized", 0L);
  g.stats.valid = st.value("valid", long(g.states.size()));
  g.stats.analyseCalls = st.value("analyse_calls", 0L);
  g.stats.seconds = st.value("seconds", 0.0);
  g.stats.cancelled = st.value("cancelled", false);
  g.stats.expanded = st.value("expanded", -1L);
  g.stats.completionRound = st.value("completion_round", 0);
  g.stats.completionRoundsDone = st.value("completion_rounds_done", 0);
  g.stats.completionRoundsSamples = st.value("completion_rounds_samples", 0);
  g.stats.completionConverged = st.value("completion_converged", false);
  g.stats.expandAgain = st.value("expand_again", std::vector<int>{});
  for (int id : g.stats.expandAgain)
    if (id < 0 || id >= int(g.states.size())) throw InputError({file, 0, "stats.expand_again", ""}, "no state " + std::to_string(id));
  return g;
}

ContactGraph loadGraphFile(const std::string& path, const Object& a, const Object& b) {
  const std::string text = readTextFile(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into a line for the message.
    const size_t at = std::min<size_t>(e.byte, text.size());
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
    throw InputError({path, line, "graph", ""}, std::string("JSON syntax error: ") + e.what());
  }
  try {
    return graphFromJson(j, a, b, path);
  } catch (const nlohmann::json::exception& e) {
    // A value of the wrong type (a string where a number belongs, ...): name the file.
    throw InputError({path, 0, "graph", ""}, std::string("unexpected JSON value: ") + e.what());
  }
}

std::string graphToGraphML(const ContactGraph& g, const Object& a, const Object& b) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"
     << "  <key id=\"cf\" for=\"node\" attr.name=\"cf\" attr.type=\"string\"/>\n"
     << "  <key id=\"dof\" for=\"node\" attr.name=\"dof\" attr.type=\"int\"/>\n"
     << "  <key id=\"seed\" for=\"node\" attr.name=\"seed\" attr.type=\"boolean\"/>\n"
     << "  <key id=\"motion\" for=\"edge\" attr.name=\"motion\" attr.type=\"string\"/>\n"
     << "  <graph id=\"contact_states\" edgedefault=\"undirected\">\n";
  for (const GraphState& s : g.states)
    os << "    <node id=\"n" << s.id << "\"><data key=\"cf\">" << xmlEscape(s.cf.text(a, b)) << "</data><data key=\"dof\">"
       << s.dof << "</data><data key=\"seed\">" << (s.seed ? "true" : "false") << "</data></node>\n";
  for (size_t k = 0; k < g.arcs.size(); ++k)
    os << "    <edge id=\"e" << k << "\" source=\"n" << g.arcs[k].from << "\" target=\"n" << g.arcs[k].to
       << "\"><data key=\"motion\">" << xmlEscape(g.arcs[k].motion) << "</data></edge>\n";
  os << "  </graph>\n</graphml>\n";
  return os.str();
}

std::string graphToDot(const ContactGraph& g, const Object& a, const Object& b) {
  std::ostringstream os;
  os << "graph contact_states {\n  node [shape=box, fontname=\"Helvetica\"];\n";
  for (const GraphState& s : g.states) {
    std::string label = s.cf.text(a, b);
    for (size_t p = 0; (p = label.find("\"", p)) != std::string::npos; p += 2) label.replace(p, 1, "\\\"");
    os << "  n" << s.id << " [label=\"" << s.id << ": " << label << "\"" << (s.seed ? ", penwidth=3" : "") << "];\n";
  }
  for (const GraphArc& arc : g.arcs) os << "  n" << arc.from << " -- n" << arc.to << " [tooltip=\"" << arc.motion << "\"];\n";
  os << "}\n";
  return os.str();
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError({path, 0, "", ""}, "cannot write the file");
    out << text;
    out.flush();
    if (!out) throw InputError({path, 0, "", ""}, "writing the file failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError({path, 0, "", ""}, "cannot replace the file: " + ec.message());
}

}  // namespace catlas
