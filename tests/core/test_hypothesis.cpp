// LN-CF hypothesis (Sec. 4.2, Theorems 3.1-3.2) and the graph file round trip.
#include <gtest/gtest.h>

#include <fstream>

#include <set>

#include "graph/ln_hypothesis.h"
#include "io/graph_json.h"
#include "test_helpers.h"

namespace catlas {
namespace {

std::set<std::string> texts(const std::vector<Hypothesis>& hs, const Scene& s) {
  std::set<std::string> out;
  for (const Hypothesis& h : hs) out.insert(h.cf.text(s.a, s.b));
  return out;
}

TEST(Hypothesis, SphereOnTheSlabTopMovesToTheFacesBoundingElements) {
  // fA0 has no bounding elements; fB0 is bounded by four edges and four vertices: eight neighbours,
  // all point contacts (a sphere is not ruled, so no L; not planar, so no PL).
  const Scene s = test::loadSample("sphere_on_slab");
  const auto pcs = neighbouringPCs(parseContactFormation("{(fA0-P-fB0,1)}", s.a, s.b).entries()[0].first, s.a, s.b);
  EXPECT_EQ(pcs.size(), 8u);
  for (const PrincipalContact& pc : pcs) {
    EXPECT_EQ(pc.type, ContactType::Point);
    EXPECT_NE(pc.b.kind, ElementKind::Face);
  }
}

TEST(Hypothesis, CubeFaceOnTheSlabChangesTypeOrElements) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactFormation cf = parseContactFormation("{(fA1-PL-fB0,1)}", s.a, s.b);
  const std::set<std::string> h = texts(hypothesiseLN(cf, s.a, s.b), s);
  EXPECT_TRUE(h.count("{(eA4-L-fB0,1)}"));  // tip onto one of its edges
  EXPECT_TRUE(h.count("{(fA1-L-eB0,1)}"));  // the face over the slab's edge
  EXPECT_FALSE(h.count("{(fA1-PL-fB0,1)}"));
  EXPECT_FALSE(h.count("{(vA4-L-fB0,1)}")) << "App. A: no vertex in a line contact";
  EXPECT_FALSE(h.count("{(eA4-P-fB0,1)}")) << "App. A: a straight edge on a plane is no point contact";
}

TEST(Hypothesis, ActionSetsNeverKeepAllNorRemoveAll) {
  const Scene s = test::loadSample("example1");
  const ContactFormation seed = parseContactFormation(s.seeds[0].cf, s.a, s.b);
  const std::vector<Hypothesis> hs = hypothesiseLN(seed, s.a, s.b);
  const std::set<std::string> h = texts(hs, s);
  EXPECT_FALSE(h.count(seed.text(s.a, s.b)));
  EXPECT_FALSE(h.count("{}"));
  // Set 2: keep one, remove the other.
  EXPECT_TRUE(h.count("{(fA0-P-fB0,1)}"));
  EXPECT_TRUE(h.count("{(fA1-P-fB0,1)}"));
  // Set 1: keep one, change the other to a neighbour (here: onto A's edge, or onto B's rim edge).
  EXPECT_TRUE(h.count("{(eA0-P-fB0,1),(fA1-P-fB0,1)}"));
  EXPECT_TRUE(h.count("{(fA0-P-eB0,1),(fA1-P-fB0,1)}"));
  for (const Hypothesis& x : hs) {
    EXPECT_LE(x.cf.card(), seed.card());  // LN: no new PC (Theorem 3.2)
    EXPECT_GE(x.kept.card(), 1);          // never change or remove all
  }
}

TEST(Hypothesis, MultiplicityCountsOccurrences) {
  const Scene s = test::loadSample("example2");
  const ContactFormation seed = parseContactFormation("{(fA0-P-fB0,2)}", s.a, s.b);
  const std::set<std::string> h = texts(hypothesiseLN(seed, s.a, s.b), s);
  EXPECT_TRUE(h.count("{(fA0-P-fB0,1)}"));                  // one of the two removed
  EXPECT_TRUE(h.count("{(eA0-P-fB0,1),(fA0-P-fB0,1)}"));    // one of the two moved onto an edge
}

TEST(GraphFile, JsonRoundTrip) {
  const Scene s = test::loadSample("cube_on_slab");
  ContactGraph g;
  GraphState a, b;
  a.id = 0, a.cf = parseContactFormation("{(fA1-PL-fB0,1)}", s.a, s.b), a.pose = parsePose("0 0 0.5 0 0 0.2"), a.seed = true;
  b.id = 1, b.cf = parseContactFormation("{(eA4-L-fB0,1)}", s.a, s.b), b.pose = parsePose("0 0 0.7071 0.7854 0 0");
  g.states = {a, b};
  g.arcs.push_back({0, 1, "rotation", {a.pose, b.pose}, {}});
  g.stats.hypothesized = 12;
  g.notes = {"completion round 1: 40 samples, 0 CFs missing"};
  const nlohmann::json j = graphToJson(g, s.name, s.a, s.b);
  EXPECT_EQ(j["states"][0]["cf"], "{(fA1-PL-fB0,1)}");
  EXPECT_EQ(j["states"][0]["pcs"][0]["type"], "PL");
  EXPECT_EQ(j["states"][0]["pose"].size(), 16u);
  const ContactGraph back = graphFromJson(j, s.a, s.b, "mem.json");
  ASSERT_EQ(back.states.size(), 2u);
  EXPECT_EQ(back.states[1].cf, b.cf);
  EXPECT_TRUE(back.states[1].pose.isApprox(b.pose, 1e-12));
  ASSERT_EQ(back.arcs.size(), 1u);
  EXPECT_EQ(back.arcs[0].motion, "rotation");
  EXPECT_EQ(back.stats.hypothesized, 12);
  EXPECT_EQ(back.notes, g.notes) << "a resumed graph keeps what earlier runs noted";
  nlohmann::json bad = j;
  bad["notes"] = {1, 2};
  try {
    graphFromJson(bad, s.a, s.b, "g.json");
    ADD_FAILURE() << "notes that are no texts must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("notes"), std::string::npos) << e.what();
  }
  EXPECT_NE(graphToDot(g, s.a, s.b).find("n0 -- n1"), std::string::npos);
  EXPECT_NE(graphToGraphML(g, s.a, s.b).find("<edge id=\"e0\" source=\"n0\" target=\"n1\">"), std::string::npos);
}

TEST(GraphFile, BadGraphNamesTheState) {
  const Scene s = test::loadSample("cube_on_slab");
  nlohmann::json j = {{"states", {{{"id", 0}, {"cf", "{(fA9-P-fB0,1)}"}, {"pose", std::vector<double>(16, 0.0)}}}}};
  try {
    graphFromJson(j, s.a, s.b, "g.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fA9"), std::string::npos) << e.what();
  }
}

TEST(GraphFile, WrongTypeNamesTheFile) {
  const Scene s = test::loadSample("cube_on_slab");
  const std::string path = ::testing::TempDir() + "wrong_type.graph.json";
  {
    std::ofstream out(path);
    out << R"({"states":[{"id":"zero","cf":"{(fA1-PL-fB0,1)}","pose":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}],"arcs":[]})";
  }
  try {
    loadGraphFile(path, s.a, s.b);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wrong_type.graph.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace catlas
