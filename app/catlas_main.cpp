// catlas: the headless command line of Contact Atlas (batch use and tests).
// Exit codes: 0 success, 1 a check failed (verify/audit), 2 bad input or usage.
#include <algorithm>
#include <atomic>
#include <fstream>
#include <csignal>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <thread>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "contact/analyse.h"
#include "contact/appendix_a.h"
#include "contact/never_read.h"
#include "contact/realise.h"
#include "contact/pose.h"
#include "graph/generator.h"
#include "io/graph_json.h"
#include "io/inspect_report.h"
#include "graph/audit.h"
#include "io/input_error.h"
#include "io/mesh_import.h"
#include "io/object_file.h"
#include "io/scene_file.h"

namespace {

constexpr const char* kUsage =
    "usage: catlas <command> [options]\n"
    "  inspect FILE [--json] [--role A|B]\n"
    "                            objects, elements and their App. A classes (object, scene or mesh file;\n"
    "                            a lone object is B when its faces are named fB*, else A)\n"
    "  import-mesh MESH --out OBJECT.yaml [--role A|B] [--scale S] [--max-triangles N]\n"
    "                            a closed mesh (.stl .obj .ply .off .gltf .glb) as an object file\n"
    "  classify SCENE --pose \"tx ty tz rx ry rz\" [--json]\n"
    "                            the contact formation at a pose of A in B's frame\n"
    "  realise SCENE --cf \"{...}\" [--pose \"tx ty tz rx ry rz\"] [--json]\n"
    "                            a pose where exactly that contact formation holds\n"
    "  generate SCENE [--seed \"CF [at tx ty tz rx ry rz]\"]... [--out graph.json] [--graphml F] [--dot F]\n"
    "           [--angular-step X] [--parametric-step X] [--M m] [--N n] [--threads t] [--auto-seeds K]\n"
    "           [--complete SAMPLES] [--complete-rounds R] [--complete-settle K] [--time-limit SECONDS]\n"
    "           [--multi-change-motions] [--met-contacts] [--resume PARTIAL.json [--drop-stale]]\n"
    "           [--join-budget CALLS] [--hypothesis-log FILE.tsv] [--verbose]\n"
    "                            grow the contact state graph from the seeds (Alg. 1), merged; a\n"
    "                            seed's pose (as audit prints it) is kept where its CF holds, else\n"
    "                            realise starts there;\n"
    "                            --complete: then seed every CF that SAMPLES random contacts find\n"
    "                            missing (each sampled CF settled K times, default 2, as audit does),\n"
    "                            up to R rounds (default 3); --multi-change-motions: search\n"
    "                            finite motions for changes of several PCs at once too; --met-contacts:\n"
    "                            a contact a keep motion runs into (CF_i and a new PC) becomes a state;\n"
    "                            --resume: go on with a partial graph (a time-limited run's; its\n"
    "                            parameters);\n"
    "                            --drop-stale: drop its states and arcs verify would fail (an older\n"
    "                            build's reading) and expand again the nodes at both ends of each\n"
    "                            dropped arc; Ctrl-C or SIGTERM stops the run as the time limit does;\n"
    "                            --join-budget: the steps of the roadmap that joins configurations of\n"
    "                            one CF into one node where Alg. 1's own test fails, and a resumed\n"
    "                            graph's nodes of one CF (default 3000 per pair; 0: off);\n"
    "                            --hypothesis-log: one tab-separated line per tested hypothesis (its\n"
    "                            states, feasible, search, the arc's node, analyse calls, seconds, why not)\n"
    "  verify SCENE graph.json   re-analyse every state, replay every arc (exit 1 on any failure)\n"
    "  audit SCENE graph.json [--samples N] [--seed S] [--settle K]\n"
    "                            random contact configurations: list every CF the graph lacks;\n"
    "                            then each CF seen settled K times (default 2; 0: off) into more\n"
    "                            constrained contacts, every configuration on the way counted\n";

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

std::string takeOption(std::vector<std::string>& args, const std::string& name);

// The role of a lone object file: --role, else B when its faces are named fB* (as B's files are), else
// A; the role's letter names the derived edges and vertices, so they match the faces' names.
template <typename Load>
std::pair<catlas::Object, std::string> loadInRole(const std::string& role, Load load) {
  if (!role.empty()) {
    if (role != "A" && role != "B") throw catlas::InputError({"", 0, "--role", role}, "must be A or B");
    return {load(role), role};
  }
  catlas::Object o = load("A");
  if (!o.faces.empty() && o.faces.front().name.rfind("fB", 0) == 0) return {load("B"), "B"};
  return {o, "A"};
}

int inspect(std::vector<std::string> args) {
  const bool json = hasFlag(args, "--json");
  const std::string role = takeOption(args, "--role");
  if (args.size() != 1) return usage("inspect needs exactly one FILE");
  const std::string& path = args[0];
  nlohmann::json out = {{"objects", nlohmann::json::array()}};
  std::string text;
  if (catlas::isMeshPath(path)) {
    const auto [o, r] = loadInRole(role, [&](const std::string& x) { return catlas::loadMeshObject(path, x); });
    out["objects"].push_back(catlas::inspectJson(o, r));
    text = catlas::inspectText(o, path);
  } else if (catlas::isSceneFile(path)) {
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
    const auto [o, r] = loadInRole(role, [&](const std::string& x) { return catlas::loadObjectFile(path, x); });
    out["objects"].push_back(catlas::inspectJson(o, r));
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

// Writes the object YAML for a mesh after building it (so a file that is written also loads).
int importMesh(std::vector<std::string> args) {
  const std::string out = takeOption(args, "--out"), role = takeOption(args, "--role");
  const std::string scale = takeOption(args, "--scale"), maxTriangles = takeOption(args, "--max-triangles");
  if (args.size() != 1 || out.empty()) return usage("import-mesh needs MESH and --out OBJECT.yaml");
  if (!role.empty() && role != "A" && role != "B") return usage("--role must be A or B");
  catlas::MeshImportOptions options;
  try {
    if (!scale.empty()) options.read.scale = catlas::evaluateConstant(scale, {});
    if (!maxTriangles.empty()) options.read.maxTriangles = std::size_t(std::max(1.0, catlas::evaluateConstant(maxTriangles, {})));
  } catch (const std::invalid_argument& e) {
    throw catlas::InputError({"", 0, "import-mesh", ""}, std::string("--scale / --max-triangles: ") + e.what());
  }
  std::string summary;
  const std::string yaml = catlas::meshObjectYaml(args[0], role.empty() ? "A" : role, options, &summary);
  catlas::writeFileAtomically(out, yaml);
  std::cout << args[0] << ": " << summary << "\nwrote " << out << "\n";
  return 0;
}

nlohmann::json analysisJson(const catlas::Scene& s, const catlas::Pose& pose, const catlas::Analysis& an) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& r : an.regions) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : r.points) pts.push_back({p.x(), p.y(), p.z()});
    nlohmann::json c = {{"a", s.a.elementName(r.pc.a)}, {"b", s.b.elementName(r.pc.b)}, {"type", catlas::toString(r.pc.type)},
                        {"points", pts}, {"normal", {r.normal.x(), r.normal.y(), r.normal.z()}}};
    if (catlas::isEdgeEdge(r.pc)) c["edge_edge"] = r.cross ? "cross" : "touch";
    if (r.alongCurve) c["along_curve"] = true;  // the point stands for a curve of contact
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
    if (r.alongCurve) out += ", one point of a curve of contact";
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
  const catlas::Analysis an = catlas::analyseDeepest(model, pose);  // the depth is printed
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
  if (const std::optional<std::string> never = catlas::whyNoPoseReads(cf, s.a, s.b))
    throw catlas::InputError({"", 0, "CF", cfText}, "no pose reads it: " + *never);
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
  // At a realised pose the rank of the conditions sees dependent PCs (a peg on a hole's bottom and
  // against its wall: 2, where counting each PC alone gives 0); else the count per PC.
  const int dof = r.ok ? catlas::manifoldDof(model, cf, r.pose, &r.analysis) : catlas::contactDof(cf, s.a, s.b);
  j["dof"] = dof;
  if (!r.ok) j["message"] = r.message;
  if (json) std::cout << j.dump(2) << "\n";
  else {
    const auto v = catlas::poseToVector(r.pose);
    std::cout << (r.ok ? "realised" : r.message) << "\npose";
    for (double x : v) std::cout << " " << x;
    std::cout << "\ndof " << dof << "\n" << analysisText(s, r.analysis);
  }
  return r.ok ? 0 : 1;
}

std::vector<std::string> takeAll(std::vector<std::string>& args, const std::string& name) {
  std::vector<std::string> out;
  for (std::string v = takeOption(args, name); !v.empty(); v = takeOption(args, name)) out.push_back(v);
  return out;
}

// The value of a numeric option (a constant expression such as "pi/24"), named in the error.
double optionValue(const std::string& name, const std::string& text) {
  try {
    return catlas::evaluateConstant(text, {});
  } catch (const std::exception& e) {
    throw catlas::InputError({"", 0, name, text}, e.what());
  }
}

double numberOption(std::vector<std::string>& args, const std::string& name, double fallback) {
  const std::string v = takeOption(args, name);
  return v.empty() ? fallback : optionValue(name, v);
}

// A count option: a whole number, at least `least` (--threads 0 means all cores; --M needs 1).
int countOption(std::vector<std::string>& args, const std::string& name, int fallback, int least) {
  const std::string text = takeOption(args, name);
  if (text.empty()) return fallback;
  const double v = optionValue(name, text);
  if (!(v >= least && v <= 1e9) || v != std::floor(v))
    throw catlas::InputError({"", 0, name, text}, "needs a whole number of at least " + std::to_string(least));
  return int(v);
}

catlas::GenerationParameters parametersFor(const catlas::Scene& s, std::vector<std::string>& args) {
  catlas::GenerationParameters p;
  p.angularStep = numberOption(args, "--angular-step", s.steps.angular);
  p.parametricStep = numberOption(args, "--parametric-step", s.steps.parametric);
  p.faceParametric = s.steps.faceParametric;
  p.faceAngular = s.steps.faceAngular;
  p.tolerance = s.tolerance;
  p.M = countOption(args, "--M", p.M, 1);
  p.N = countOption(args, "--N", p.N, 1);
  p.threads = countOption(args, "--threads", 0, 0);
  p.completionSamples = countOption(args, "--complete", 0, 0);
  p.completionRounds = countOption(args, "--complete-rounds", p.completionRounds, 1);
  p.completionSettles = countOption(args, "--complete-settle", catlas::kDefaultSettlesPerCF, 0);  // as audit's --settle
  p.multiChangeMotions = hasFlag(args, "--multi-change-motions");
  p.metContacts = hasFlag(args, "--met-contacts");
  p.joinBudget = countOption(args, "--join-budget", p.joinBudget, 0);
  return p;
}

// A resumed run's parameters: the graph file's, which its states were found with; only the threads
// and audit-guided completion may be given anew. The scene's tolerance must be the graph's.
catlas::GenerationParameters resumedParameters(const catlas::ContactGraph& partial, const catlas::Scene& s,
                                               const std::string& file, std::vector<std::string>& args) {
  catlas::GenerationParameters p = partial.parameters;
  if (std::abs(p.tolerance - s.tolerance) > 1e-12 * std::max(1.0, std::abs(s.tolerance)))
    throw catlas::InputError({file, 0, "parameters", "tolerance"}, "the graph was generated with tolerance " +
                                                                        std::to_string(p.tolerance) + ", the scene has " +
                                                                        std::to_string(s.tolerance));
  p.threads = countOption(args, "--threads", 0, 0);
  p.completionSamples = countOption(args, "--complete", p.completionSamples, 0);
  p.completionRounds = countOption(args, "--complete-rounds", p.completionRounds, 1);
  p.completionSettles = countOption(args, "--complete-settle", p.completionSettles, 0);
  p.joinBudget = countOption(args, "--join-budget", p.joinBudget, 0);
  return p;
}

// "tx ty tz rx ry rz" in all 17 digits: a tolerance-thin CF does not hold at a pose rounded to six
// (and `generate --seed "CF at pose ..."` takes the text as printed).
std::string poseDigits(const catlas::Pose& p) {
  std::ostringstream out;
  out.precision(17);
  const char* sep = "";
  for (double x : catlas::poseToVector(p)) out << sep << x, sep = " ";
  return out.str();
}

// A --seed's text: the CF, optionally followed by "at tx ty tz rx ry rz" (or "at pose ...", as
// `catlas audit` prints a missing CF's line), a configuration of it. A CF that only
// occurs in rare configurations (two of A's elements against B's wall and rim at once) is not found
// by realise's generic starts; the audit's pose lets such a CF seed a resumed run.
std::pair<std::string, std::string> splitSeedText(const std::string& text) {
  const size_t close = text.rfind('}');
  if (close == std::string::npos) return {text, ""};
  std::string rest = text.substr(close + 1);
  const size_t first = rest.find_first_not_of(" \t");
  rest = first == std::string::npos ? "" : rest.substr(first);
  for (const std::string word : {"at pose", "at"})
    if (rest.compare(0, word.size(), word) == 0) {
      rest = rest.substr(word.size());
      break;
    }
  return {text.substr(0, close + 1), rest};
}

catlas::Pose seedPose(const std::string& poseText, const std::string& seedText) {
  try {
    return catlas::parsePose(poseText);
  } catch (const catlas::InputError& e) {
    throw catlas::InputError({"", 0, "--seed", seedText}, "its pose: " + e.message());
  }
}

std::vector<catlas::SeedState> seedsFor(const catlas::Scene& s, const std::vector<std::string>& texts) {
  std::vector<catlas::SeedState> seeds;
  auto poseOf = [&](const catlas::ContactFormation& cf) -> std::optional<catlas::Pose> {
    for (const auto& seed : s.seeds)
      if (seed.pose && catlas::parseContactFormation(seed.cf, s.a, s.b) == cf) return catlas::poseFromVector(*seed.pose);
    return std::nullopt;
  };
  if (texts.empty())
    for (const auto& seed : s.seeds) {
      const catlas::ContactFormation cf = catlas::parseContactFormation(seed.cf, s.a, s.b);
      seeds.push_back({cf, seed.pose ? std::optional<catlas::Pose>(catlas::poseFromVector(*seed.pose)) : std::nullopt});
    }
  for (const std::string& t : texts) {
    const auto [cfText, poseText] = splitSeedText(t);
    const catlas::ContactFormation cf = catlas::parseContactFormation(cfText, s.a, s.b);
    // A given pose is kept as it is where the CF holds there (as a completion's sampled seed is: a
    // tolerance-thin CF's region is too thin for realise's least squares to stay in), else realise
    // starts from it.
    if (poseText.empty()) seeds.push_back({cf, poseOf(cf)});
    else seeds.push_back({cf, seedPose(poseText, t), true});
  }
  for (const auto& seed : seeds) {
    std::string why;
    if (!catlas::possibleContactFormation(seed.cf, s.a, s.b, &why))
      throw catlas::InputError({s.file, 0, "seed", seed.cf.text(s.a, s.b)}, "ruled out by App. A: " + why);
  }
  return seeds;
}

// Ctrl-C or a kill (SIGINT, SIGTERM) during generate cancels the run like the time limit does: the
// consistent partial graph is still written (--out), so hours of a long run are not lost and it can
// be resumed. A second signal ends the process at once (the default action, restored by the first).
std::atomic<bool>* gCancelOnSignal = nullptr;

void cancelOnSignal(int sig) {
  if (gCancelOnSignal) gCancelOnSignal->store(true);
  std::signal(sig, SIG_DFL);
}

int generateCommand(std::vector<std::string> args) {
  const std::string out = takeOption(args, "--out"), graphml = takeOption(args, "--graphml"), dot = takeOption(args, "--dot");
  const std::vector<std::string> seedTexts = takeAll(args, "--seed");
  const std::string autoSeeds = takeOption(args, "--auto-seeds");
  const bool verbose = hasFlag(args, "--verbose");
  const std::string hypothesisLog = takeOption(args, "--hypothesis-log");
  const double timeLimit = numberOption(args, "--time-limit", 0);
  const std::string resumeFrom = takeOption(args, "--resume");
  catlas::ResumeOptions resumeOptions;
  resumeOptions.dropStale = hasFlag(args, "--drop-stale");
  if (resumeOptions.dropStale && resumeFrom.empty()) return usage("--drop-stale is for --resume");
  if (args.empty()) return usage("generate needs SCENE");
  const std::string scenePath = args.front();
  args.erase(args.begin());
  const catlas::Scene s = catlas::loadSceneFile(scenePath);
  std::optional<catlas::ContactGraph> partial;
  if (!resumeFrom.empty()) {
    for (const char* fixed : {"--angular-step", "--parametric-step", "--M", "--N", "--multi-change-motions", "--met-contacts"})
      if (std::find(args.begin(), args.end(), fixed) != args.end())
        return usage(std::string("--resume takes ") + fixed + " from the graph file's parameters");
    partial = catlas::loadGraphFile(resumeFrom, s.a, s.b);
  }
  catlas::GenerationParameters params = partial ? resumedParameters(*partial, s, resumeFrom, args) : parametersFor(s, args);
  if (!args.empty()) return usage("unknown option '" + args.front() + "'");
  const catlas::ContactModel model(s.a, s.b, s.tolerance);
  std::vector<catlas::SeedState> seeds = seedsFor(s, seedTexts);
  if (!autoSeeds.empty()) {
    const int count = int(catlas::evaluateConstant(autoSeeds, {}));
    // A settled seed's CF holds at its pose, which is kept (a thin CF's region may not hold realise).
    for (const auto& cf : catlas::automaticSeeds(model, count, 1)) {
      std::cerr << "automatic seed " << cf.cf.text(s.a, s.b) << " (" << catlas::contactDof(cf.cf, s.a, s.b) << " DOF) at pose "
                << poseDigits(cf.pose) << "\n";
      seeds.push_back({cf.cf, cf.pose, true});
    }
  }
  // A resumed graph has its seeds already (the scene's, --seed's or automatic ones of its first run).
  if (seeds.empty() && !partial) return usage("no seeds: the scene has none and no --seed was given");
  catlas::GenerationControl control;
  if (verbose)
    control.progress = [](const catlas::GenerationProgress& p, const catlas::ContactGraph&) {
      std::cerr << "  " << p.states << " states, " << p.queue << " queued, " << p.hypotheses << " hypotheses, " << p.elapsed << " s"
                << (p.phase.empty() ? "" : "; " + p.phase) << "\n";
    };
  // --hypothesis-log: one tab-separated line per tested hypothesis, written as each node is expanded
  // (flushed per line, so a long run's log can be read while it runs and survives a kill).
  std::ofstream hypLog;
  if (!hypothesisLog.empty()) {
    hypLog.open(hypothesisLog);
    if (!hypLog) throw catlas::InputError({hypothesisLog, 0, "file", ""}, "cannot write the hypothesis log");
    hypLog << "from\tfrom_cf\tcf\taction\tfeasible\tsearch\tmotion\tto\tnew_node\tanalyse_calls\tseconds\twhy_not\n";
    control.hypothesis = [&](const catlas::HypothesisOutcome& o) {
      hypLog << o.from << '\t' << o.fromCf.text(s.a, s.b) << '\t' << o.cf.text(s.a, s.b) << '\t' << (o.removal ? "remove" : "change")
             << '\t' << (o.feasible ? 1 : 0) << '\t' << o.search << '\t' << o.kind << '\t' << o.to << '\t' << (o.newNode ? 1 : 0)
             << '\t' << o.analyseCalls << '\t' << o.seconds << '\t' << o.whyNot << std::endl;
    };
  }
  static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler stores to it");
  gCancelOnSignal = &control.cancel;
  std::signal(SIGINT, cancelOnSignal);
  std::signal(SIGTERM, cancelOnSignal);
  // --time-limit: a watchdog cancels the run, which then returns its consistent partial graph.
  std::mutex doneMutex;
  std::condition_variable doneSignal;
  bool done = false;
  std::thread watchdog;
  if (timeLimit > 0)
    watchdog = std::thread([&] {
      std::unique_lock lock(doneMutex);
      if (!doneSignal.wait_for(lock, std::chrono::duration<double>(timeLimit), [&] { return done; })) control.cancel = true;
    });
  auto stopWatchdog = [&] {
    if (!watchdog.joinable()) return;
    {
      std::lock_guard lock(doneMutex);
      done = true;
    }
    doneSignal.notify_all();
    watchdog.join();
  };
  catlas::ContactGraph g;
  try {
    g = partial ? catlas::resumeGraph(model, *partial, seeds, params, &control, resumeOptions) : catlas::generateGraph(model, seeds, params, &control);
  } catch (const std::invalid_argument& e) {
    stopWatchdog();
    throw catlas::InputError({resumeFrom, 0, "graph", ""}, e.what());
  }
  stopWatchdog();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  gCancelOnSignal = nullptr;
  if (g.partial) std::cerr << "catlas: cancelled (time limit or signal); the graph is partial\n";
  std::cout << "states " << g.states.size() << ", arcs " << g.arcs.size() << ", hypothesized " << g.stats.hypothesized
            << ", analyse calls " << g.stats.analyseCalls << ", " << g.stats.seconds << " s\n";
  for (const auto& n : g.notes) std::cout << "note: " << n << "\n";
  for (const auto& st : g.states)
    std::cout << "  " << st.id << (st.seed ? "*" : " ") << " " << st.cf.text(s.a, s.b) << " dof " << st.dof << "\n";
  if (!out.empty()) catlas::writeFileAtomically(out, catlas::graphToJson(g, s.name, s.a, s.b).dump(1) + "\n");
  if (!graphml.empty()) catlas::writeFileAtomically(graphml, catlas::graphToGraphML(g, s.a, s.b));
  if (!dot.empty()) catlas::writeFileAtomically(dot, catlas::graphToDot(g, s.a, s.b));
  return 0;
}

int verifyCommand(std::vector<std::string> args) {
  if (args.size() != 2) return usage("verify needs SCENE and graph.json");
  const catlas::Scene s = catlas::loadSceneFile(args[0]);
  const catlas::ContactGraph g = catlas::loadGraphFile(args[1], s.a, s.b);
  const catlas::ContactModel model(s.a, s.b, g.parameters.tolerance);
  const catlas::VerifyReport r = catlas::verifyGraph(model, g);
  for (const auto& f : r.failures) std::cout << "FAIL " << f << "\n";
  std::cout << r.statesChecked << " states, " << r.arcsChecked << " arcs (" << r.posesChecked << " poses) checked, "
            << r.failures.size() << " failures\n";
  return r.failures.empty() ? 0 : 1;
}

int auditCommand(std::vector<std::string> args) {
  const int samples = countOption(args, "--samples", 1000, 1);
  const unsigned seed = unsigned(countOption(args, "--seed", 1, 0));
  const int settles = countOption(args, "--settle", catlas::kDefaultSettlesPerCF, 0);
  if (args.size() != 2) return usage("audit needs SCENE and graph.json");
  const catlas::Scene s = catlas::loadSceneFile(args[0]);
  const catlas::ContactGraph g = catlas::loadGraphFile(args[1], s.a, s.b);
  const catlas::ContactModel model(s.a, s.b, g.parameters.tolerance);
  const catlas::AuditReport r = catlas::auditGraph(model, g, samples, seed, nullptr, 0, settles);
  std::cout << r.samples << " contact configurations, " << r.settled << " settles from the CFs they show, " << r.distinct.size()
            << " distinct CFs, " << r.missing.size()
            << " missing from the graph\n";
  for (const auto& mcf : r.missing) {
    std::cout << "MISSING " << mcf.cf.text(s.a, s.b) << " (seen " << mcf.count << "x) at pose " << poseDigits(mcf.pose) << "\n";
    // Such a CF holds no configuration; analyse() read it within the tolerance. No search could
    // reach it, and `generate --seed` refuses it: it is a reading to mend, not a state to add.
    if (std::string why; !catlas::possibleContactFormation(mcf.cf, s.a, s.b, &why))
      std::cout << "  ruled out: " << why << " -- an analyse() reading, not a missing state\n";
  }
  return r.missing.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage("no command given");
  const std::string cmd = args.front();
  args.erase(args.begin());
  // `catlas generate --help` asks for help, not for a scene called "--help".
  const bool helpAsked = std::find_if(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; }) != args.end();
  if (cmd == "--help" || cmd == "-h" || cmd == "help" || helpAsked) {
    std::cout << kUsage;
    return 0;
  }
  try {
    if (cmd == "inspect") return inspect(args);
    if (cmd == "import-mesh") return importMesh(args);
    if (cmd == "classify") return classify(args);
    if (cmd == "realise" || cmd == "realize") return realiseCommand(args);
    if (cmd == "generate") return generateCommand(args);
    if (cmd == "verify") return verifyCommand(args);
    if (cmd == "audit") return auditCommand(args);
    return usage("unknown command '" + cmd + "'");
  } catch (const catlas::InputError& e) {
    std::cerr << "catlas: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "catlas: error: " << e.what() << "\n";
    return 2;
  }
}
