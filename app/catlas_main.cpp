// catlas: the headless command line of Contact Atlas (batch use and tests).
// Exit codes: 0 success, 1 a check failed (verify/audit), 2 bad input or usage.
#include <iostream>
#include <string>
#include <vector>

#include "io/inspect_report.h"
#include "io/input_error.h"
#include "io/object_file.h"
#include "io/scene_file.h"

namespace {

constexpr const char* kUsage =
    "usage: catlas <command> [options]\n"
    "  inspect FILE [--json]     objects, elements and their App. A classes (object or scene file)\n";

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

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage("no command given");
  const std::string cmd = args.front();
  args.erase(args.begin());
  try {
    if (cmd == "inspect") return inspect(args);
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
