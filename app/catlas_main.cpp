// catlas: the headless command line of Contact Atlas (batch use and tests).
// Exit codes: 0 success, 1 a check failed (verify/audit), 2 bad input or usage.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "contact/analyse.h"
#include "contact/appendix_a.h"
#include "contact/realise.h"
#include "contact/pose.h"
#include "io/inspect_report.h"
#include "io/input_error.h"
#include "io/object_file.h"
#include "io/scene_file.h"

namespace {

constexpr const char* kUsage =
    "usage: catlas <command> [options]\n"
    "  inspect FILE [--json]     objects, elements and their App. A classes (object or scene file)\n"
    "  classify SCENE --pose \"tx ty tz rx ry rz\" [--json]\n"
    "                            the contact formation at a pose of A in B's frame\n"
    "  realise SCENE --cf \"{...}\" [--pose \"tx ty tz rx ry rz\"] [--json]\n"
    "                            a pose where exactly that contact formation holds\n";

int usage(const std::string& why) {
  std::cerr << "catlas: " << why << "\n" << kUsage;
  return 2;
}

bool hasFlag(std::vector<std::string>& args, const std::string& flag) {
  for (auto it = args.begin(); it != args.end(); ++it)
    if (*it == flag) {
      args.erase(it);
      return true;
    }
  return false;
}

int inspect(std::vector<std::string> args) {
  const bool json = hasFlag(args, "--json");
  if (args.size() != 1) return usage("inspect needs exactly one FILE");
  const std::string& path = args[0];
  nlohmann::json out = {{"objects", nlohmann::json::array()}};
  std::string text;
  if (catlas::isSceneFile(path)) {
    const catlas::Scene s = catlas::loadSceneFile(path);
    out["scene"] = s.name;
    out["objects"].push_back(catlas::inspectJson(s.a, "A"));
    out["objects"].push_back(catlas::inspectJson(s.b, "B"));
    nlohmann::json seeds = nlohmann::json::array();
    for (const auto& seed : s.seeds) seeds.push_back(seed.cf);
    out["seeds"] = seeds;
    out["steps"] = {{"angular", s.steps.angular}, {"parametric", s.steps.parametric}};
    text = "scene " + s.name + "\n" + catlas::inspectText(s.a, "A (moving)") + catlas::inspectText(s.b, "B (fixed)");
    for (const auto& seed : s.seeds) text += "seed " + seed.cf + "\n";
  } else {
    const catlas::Object o = catlas::loadObjectFile(path, "A");
    out["objects"].push_back(catlas::inspectJson(o, "A"));
    text = catlas::inspectText(o, path);
  }
  if (json) std::cout << out.dump(2) << "\n";
  else std::cout << text;
  return 0;
}

std::string takeOption(std::vector<std::string>& args, const std::string& name) {
  for (auto it = args.begin(); it != args.end(); ++it)
    if (*it == name) {
      if (it + 1 == args.end()) throw catlas::InputError({"", 0, name, ""}, "needs a value");
      std::string v = *(it + 1);
      args.erase(it, it + 2);
      return v;
    }
  return {};
}

nlohmann::json analysisJson(const catlas::Scene& s, const catlas::Pose& pose, const catlas::Analysis& an) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& r : an.regions) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : r.points) pts.push_back({p.x(), p.y(), p.z()});
    nlohmann::json c = {{"a", s.a.elementName(r.pc.a)}, {"b", s.b.elementName(r.pc.b)}, {"type", catlas::toString(r.pc.type)},
                        {"points", pts}, {"normal", {r.normal.x(), r.normal.y(), r.normal.z()}}};
    if (catlas::isEdgeEdge(r.pc)) c["edge_edge"] = r.cross ? "cross" : "touch";
    contacts.push_back(c);
  }
  const auto m = catlas::poseToRowMajor(pose);
  return {{"penetration", an.penetration}, {"depth", an.depth}, {"cf", an.cf.text(s.a, s.b)},
          {"pose", std::vector<double>(m.begin(), m.end())}, {"contacts", contacts}};
}

std::string analysisText(const catlas::Scene& s, const catlas::Analysis& an) {
  std::string out;
  if (an.penetration) return "penetration (depth " + std::to_string(an.depth) + ")\n";
  out += "cf " + an.cf.text(s.a, s.b) + "\n";
  for (const auto& r : an.regions) {
    out += "  " + catlas::pcText(r.pc, s.a, s.b) + (catlas::isEdgeEdge(r.pc) ? (r.cross ? " (cross)" : " (touch)") : "") + " at";
    for (const auto& p : r.points) out += " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
    out += "\n";
  }
  return out;
}

int classify(std::vector<std::string> args) {
  const bool json = hasFlag(args, "--json");
  const std::string poseText = takeOption(args, "--pose");
  if (args.size() != 1 || poseText.empty()) return usage("classify needs SCENE and --pose \"tx ty tz rx ry rz\"");
  const catlas::Scene s = catlas::loadSceneFile(args[0]);
  const catlas::Pose pose = catlas::parsePose(poseText);
  const catlas::ContactModel model(s.a, s.b, s.tolerance);
  const catlas::Analysis an = catlas::analyse(model, pose);
  if (json) std::cout << analysisJson(s, pose, an).dump(2) << "\n";
  else std::cout << analysisText(s, an);
  return 0;
}

int realiseCommand(std::vector<std::string> args) {
  const bool json = hasFlag(args, "--json");
  const std::string cfText = takeOption(args, "--cf");
  const std::string poseText = takeOption(args, "--pose");
  if (args.size() != 1 || cfText.empty()) return usage("realise needs SCENE and --cf \"{...}\"");
  const catlas::Scene s = catlas::loadSceneFile(args[0]);
  const catlas::ContactFormation cf = catlas::parseContactFormation(cfText, s.a, s.b);
  std::string why;
  if (!catlas::possibleContactFormation(cf, s.a, s.b, &why))
    throw catlas::InputError({"", 0, "CF", cfText}, "ruled out by App. A: " + why);
  const catlas::ContactModel model(s.a, s.b, s.tolerance);
  catlas::RealiseResult r;
  if (!poseText.empty()) {
    r = catlas::realise(model, cf, catlas::parsePose(poseText));
  } else {
    // A pose recorded with this seed in the scene is the natural start; else search above B.
    std::optional<catlas::Pose> start;
    for (const auto& seed : s.seeds)
      if (seed.pose && catlas::parseContactFormation(seed.cf, s.a, s.b) == cf) start = catlas::poseFromVector(*seed.pose);
    r = start ? catlas::realise(model, cf, *start) : catlas::realiseAnywhere(model, cf);
  }
  nlohmann::json j = analysisJson(s, r.pose, r.analysis);
  j["realised"] = r.ok;
  j["dof"] = catlas::contactDof(cf, s.a, s.b);
  if (!r.ok) j["message"] = r.message;
  if (json) std::cout << j.dump(2) << "\n";
  else {
    const auto v = catlas::poseToVector(r.pose);
    std::cout << (r.ok ? "realised" : r.message) << "\npose";
    for (double x : v) std::cout << " " << x;
    std::cout << "\ndof " << catlas::contactDof(cf, s.a, s.b) << "\n" << analysisText(s, r.analysis);
  }
  return r.ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage("no command given");
  const std::string cmd = args.front();
  args.erase(args.begin());
  try {
    if (cmd == "inspect") return inspect(args);
    if (cmd == "classify") return classify(args);
    if (cmd == "realise" || cmd == "realize") return realiseCommand(args);
    if (cmd == "--help" || cmd == "help") {
      std::cout << kUsage;
      return 0;
    }
    return usage("unknown command '" + cmd + "'");
  } catch (const catlas::InputError& e) {
    std::cerr << "catlas: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "catlas: error: " << e.what() << "\n";
    return 2;
  }
}
