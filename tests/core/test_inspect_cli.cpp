// `catlas inspect FILE --json`: the shape of the report (objects -> faces / edges / vertices with their
// App. A classes) and a few concrete values from the paper's Example 3 (Fig. 25(c)) and Example 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "test_helpers.h"

namespace catlas {
namespace {

using nlohmann::json;

struct CliResult {
  int exitCode = -1;
  std::string out;  // stdout only (stderr goes to the test log)
};

CliResult runCli(const std::string& args) {
  const std::string cmd = std::string("'") + CATLAS_CLI + "' " + args;
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  return r;
}

json inspectJson(const std::string& path) {
  const CliResult r = runCli("inspect '" + path + "' --json");
  EXPECT_EQ(r.exitCode, 0) << r.out;
  json j = json::parse(r.out, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(j.is_discarded()) << "not JSON:\n" << r.out;
  return j;
}

const std::set<std::string> kFaceShapes{"convex", "concave", "convex-concave", "flat"};
const std::set<std::string> kEdgeClasses{"convex", "concave", "convex-in-valley", "concave-on-hump"};
const std::set<std::string> kVertexClasses{"convex", "concave", "convex-concave"};

std::set<std::string> namesOf(const json& list) {
  std::set<std::string> s;
  for (const json& x : list) s.insert(x.at("name").get<std::string>());
  return s;
}

// The required shape of one object's report; cross-references must name elements of the same object.
void expectObjectShape(const json& o) {
  ASSERT_TRUE(o.is_object());
  ASSERT_TRUE(o.contains("name") && o["name"].is_string());
  const std::string obj = o["name"];
  SCOPED_TRACE("object " + obj);
  ASSERT_TRUE(o.contains("faces") && o["faces"].is_array() && !o["faces"].empty());
  ASSERT_TRUE(o.contains("edges") && o["edges"].is_array());
  ASSERT_TRUE(o.contains("vertices") && o["vertices"].is_array());
  const std::set<std::string> faces = namesOf(o["faces"]), edges = namesOf(o["edges"]);
  EXPECT_EQ(faces.size(), o["faces"].size()) << "face names are unique";
  EXPECT_EQ(edges.size(), o["edges"].size()) << "edge names are unique";
  for (const json& f : o["faces"]) {
    SCOPED_TRACE(f.dump());
    ASSERT_TRUE(f["name"].is_string());
    EXPECT_EQ(f["name"].get<std::string>().rfind("f" + obj, 0), 0u);
    ASSERT_TRUE(f["patches"].is_number_unsigned());
    EXPECT_GE(f["patches"].get<int>(), 1);
    ASSERT_TRUE(f["planar"].is_boolean());
    ASSERT_TRUE(f["ruled"].is_boolean());
    ASSERT_TRUE(f["shape"].is_string());
    EXPECT_TRUE(kFaceShapes.count(f["shape"].get<std::string>()));
    if (f["planar"].get<bool>()) {
      EXPECT_EQ(f["shape"], "flat");
      EXPECT_TRUE(f["ruled"].get<bool>()) << "a plane is ruled";
    }
  }
  for (const json& e : o["edges"]) {
    SCOPED_TRACE(e.dump());
    ASSERT_TRUE(e["name"].is_string());
    EXPECT_EQ(e["name"].get<std::string>().rfind("e" + obj, 0), 0u);
    ASSERT_TRUE(e["straight"].is_boolean());
    ASSERT_TRUE(e["class"].is_string());
    EXPECT_TRUE(kEdgeClasses.count(e["class"].get<std::string>()));
    ASSERT_TRUE(e["faces"].is_array());
    ASSERT_EQ(e["faces"].size(), 2u);
    for (const json& f : e["faces"]) EXPECT_TRUE(faces.count(f.get<std::string>()));
  }
  for (const json& v : o["vertices"]) {
    SCOPED_TRACE(v.dump());
    ASSERT_TRUE(v["name"].is_string());
    EXPECT_EQ(v["name"].get<std::string>().rfind("v" + obj, 0), 0u);
    ASSERT_TRUE(v["class"].is_string());
    EXPECT_TRUE(kVertexClasses.count(v["class"].get<std::string>()));
    ASSERT_TRUE(v["edges"].is_array());
    for (const json& e : v["edges"]) EXPECT_TRUE(edges.count(e.get<std::string>()));
  }
}

const json& named(const json& list, const std::string& name) {
  for (const json& x : list)
    if (x.at("name") == name) return x;
  ADD_FAILURE() << "no element " << name;
  static const json none = json::object();
  return none;
}

std::set<std::string> strings(const json& list) {
  std::set<std::string> s;
  for (const json& x : list) s.insert(x.get<std::string>());
  return s;
}

TEST(InspectCli, Example3SceneJson) {
  const json j = inspectJson(test::samplePath("example3/scene.yaml"));
  ASSERT_TRUE(j.is_object());
  ASSERT_TRUE(j.contains("objects") && j["objects"].is_array());
  ASSERT_EQ(j["objects"].size(), 2u);
  const json& a = j["objects"][0];
  const json& b = j["objects"][1];
  EXPECT_EQ(a["name"], "A");
  EXPECT_EQ(b["name"], "B");
  expectObjectShape(a);
  expectObjectShape(b);
  EXPECT_EQ(a["faces"].size(), 4u);
  EXPECT_EQ(a["edges"].size(), 6u);
  EXPECT_EQ(a["vertices"].size(), 4u);

  // Object A: the sphere octant, convex everywhere.
  const json& fA0 = named(a["faces"], "fA0");
  EXPECT_EQ(fA0["patches"], 1);
  EXPECT_EQ(fA0["planar"], false);
  EXPECT_EQ(fA0["ruled"], false);
  EXPECT_EQ(fA0["shape"], "convex");
  const json& eA0 = named(a["edges"], "eA0");  // on the x axis, between fA1 (y = 0) and fA3 (z = 0)
  EXPECT_EQ(eA0["straight"], true);
  EXPECT_EQ(eA0["class"], "convex");
  EXPECT_EQ(strings(eA0["faces"]), (std::set<std::string>{"fA1", "fA3"}));
  const json& vA1 = named(a["vertices"], "vA1");  // (2, 0, 0)
  EXPECT_EQ(vA1["class"], "convex");
  EXPECT_EQ(strings(vA1["edges"]), (std::set<std::string>{"eA0", "eA3", "eA5"}));
  for (const json& v : a["vertices"]) EXPECT_EQ(v["class"], "convex") << v.dump();

  // Object B (Fig. 25(c)): concave vertex vB0, convex-concave vB1-vB3, concave straight eB0-eB2, convex
  // curved eB3-eB5; f_B0 is one face of two patches.
  EXPECT_EQ(named(b["faces"], "fB0")["patches"], 2);
  EXPECT_EQ(named(b["faces"], "fB0")["shape"], "convex");
  for (const char* f : {"fB1", "fB2", "fB3"}) {
    EXPECT_EQ(named(b["faces"], f)["planar"], true) << f;
    EXPECT_EQ(named(b["faces"], f)["shape"], "flat") << f;
  }
  const json& vB0 = named(b["vertices"], "vB0");
  EXPECT_EQ(vB0["class"], "concave");
  EXPECT_EQ(strings(vB0["edges"]), (std::set<std::string>{"eB0", "eB1", "eB2"}));
  for (const char* v : {"vB1", "vB2", "vB3"}) EXPECT_EQ(named(b["vertices"], v)["class"], "convex-concave") << v;
  const json& eB0 = named(b["edges"], "eB0");
  EXPECT_EQ(eB0["class"], "concave");
  EXPECT_EQ(eB0["straight"], true);
  EXPECT_EQ(strings(eB0["faces"]), (std::set<std::string>{"fB1", "fB3"}));
  for (const char* e : {"eB1", "eB2"}) {
    EXPECT_EQ(named(b["edges"], e)["class"], "concave") << e;
    EXPECT_EQ(named(b["edges"], e)["straight"], true) << e;
  }
  for (const char* e : {"eB3", "eB4", "eB5"}) {
    EXPECT_EQ(named(b["edges"], e)["class"], "convex") << e;
    EXPECT_EQ(named(b["edges"], e)["straight"], false) << e;
  }

  // The scene's own entries: its name, the seed as recorded, the paper's steps.
  EXPECT_EQ(j["scene"], "Example 3");
  ASSERT_TRUE(j["seeds"].is_array());
  ASSERT_EQ(j["seeds"].size(), 1u);
  EXPECT_EQ(j["seeds"][0], "{(fA1-PL-fB2,1),(fA2-PL-fB1,1),(fA3-PL-fB3,1)}");
  EXPECT_NEAR(j["steps"]["angular"].get<double>(), 3.14159265358979323846 / 24, 1e-15);
  EXPECT_NEAR(j["steps"]["parametric"].get<double>(), 1.0 / 25, 1e-15);
}

TEST(InspectCli, ObjectFileJson) {
  // An object file (not a scene) is inspected as object A.
  const json j = inspectJson(test::samplePath("example2/object_a.yaml"));
  ASSERT_TRUE(j.contains("objects") && j["objects"].is_array());
  ASSERT_EQ(j["objects"].size(), 1u);
  const json& a = j["objects"][0];
  EXPECT_EQ(a["name"], "A");
  expectObjectShape(a);
  EXPECT_FALSE(j.contains("seeds"));
  EXPECT_EQ(a["faces"].size(), 3u);
  EXPECT_EQ(a["edges"].size(), 3u);
  EXPECT_EQ(a["vertices"].size(), 2u);
  EXPECT_EQ(named(a["faces"], "fA0")["shape"], "convex");
  EXPECT_EQ(named(a["faces"], "fA1")["shape"], "flat");
  EXPECT_EQ(named(a["edges"], "eA1")["straight"], true);  // on the z axis
  EXPECT_EQ(named(a["edges"], "eA0")["straight"], false);
  const json& vA1 = named(a["vertices"], "vA1");  // the pole (0, 0, 2.5)
  EXPECT_EQ(vA1["class"], "convex");
  EXPECT_EQ(strings(vA1["edges"]), (std::set<std::string>{"eA0", "eA1", "eA2"}));
}

// A lone B file (faces named fB*) names its derived edges and vertices with B, as the scene does;
// --role overrides, and a role other than A or B is an input error.
TEST(InspectCli, ALoneObjectFileOfBNamesItsDerivedElementsWithB) {
  const std::string slab = test::samplePath("sphere_on_slab/slab.yaml");
  const json j = inspectJson(slab);
  ASSERT_EQ(j["objects"].size(), 1u);
  const json& b = j["objects"][0];
  EXPECT_EQ(b["name"], "B");
  EXPECT_EQ(b["edges"].size(), 12u);
  EXPECT_EQ(b["vertices"].size(), 8u);
  for (const json& e : b["edges"]) EXPECT_EQ(e["name"].get<std::string>().substr(0, 2), "eB");
  for (const json& v : b["vertices"]) EXPECT_EQ(v["name"].get<std::string>().substr(0, 2), "vB");
  const CliResult asA = runCli("inspect '" + slab + "' --json --role A");
  ASSERT_EQ(asA.exitCode, 0);
  EXPECT_EQ(json::parse(asA.out)["objects"][0]["edges"][0]["name"], "eA0");
  EXPECT_EQ(runCli("inspect '" + slab + "' --role C 2>/dev/null").exitCode, 2);
}

TEST(InspectCli, TextReportAndUsage) {
  const CliResult text = runCli("inspect '" + test::samplePath("example1/scene.yaml") + "'");
  EXPECT_EQ(text.exitCode, 0);
  EXPECT_NE(text.out.find("scene Example 1"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("fB0: curved, concave"), std::string::npos) << text.out;
  // No FILE, or an unknown command: usage, exit code 2.
  EXPECT_EQ(runCli("inspect 2>/dev/null").exitCode, 2);
  EXPECT_EQ(runCli("no-such-command 2>/dev/null").exitCode, 2);
}

TEST(InspectCli, HelpAfterACommandPrintsTheUsage) {
  // Before, `catlas generate --help` took "--help" for the scene file and failed to open it.
  for (const char* line : {"--help", "help", "generate --help", "audit -h", "classify x.yaml --help"}) {
    const CliResult r = runCli(std::string(line) + " 2>/dev/null");
    EXPECT_EQ(r.exitCode, 0) << line;
    EXPECT_NE(r.out.find("usage: catlas <command>"), std::string::npos) << line << ":\n" << r.out;
    EXPECT_NE(r.out.find("generate SCENE"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace catlas
