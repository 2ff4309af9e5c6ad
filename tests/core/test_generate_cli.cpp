// `catlas generate` interrupted by a signal (Ctrl-C, or a kill from a batch system) cancels the run as
// the time limit does: it still writes the consistent partial graph, which verify accepts and which
// --resume can go on from. Before, a signal ended the process and hours of a long run were lost.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "test_helpers.h"

namespace catlas {
namespace {

int runShell(const std::string& script) {
  const int status = std::system(("/bin/sh -c '" + script + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(GenerateCli, ASignalCancelsTheRunAndTheGraphIsStillWritten) {
  const std::string dir = ::testing::TempDir() + "catlas_signal_test";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/ex3.json", log = dir + "/log.txt";
  std::filesystem::remove(out);
  const std::string scene = test::samplePath("example3/scene.yaml");
  for (const char* sig : {"INT", "TERM"}) {
    // Example 3 takes hours; two seconds in, it is well inside the expansion.
    const int rc = runShell(std::string("\"") + CATLAS_CLI + "\" generate \"" + scene + "\" --out \"" + out +
                            "\" > \"" + log + "\" 2>&1 & pid=$!; sleep 2; kill -" + sig +
                            " $pid; wait $pid; exit $?");
    EXPECT_EQ(rc, 0) << "SIG" << sig;
    std::ifstream in(out);
    ASSERT_TRUE(in.good()) << "SIG" << sig << ": no graph written";
    const nlohmann::json g = nlohmann::json::parse(in);
    EXPECT_TRUE(g.value("partial", false)) << "SIG" << sig;
    ASSERT_GE(g["states"].size(), 1u);
    EXPECT_TRUE(g["states"][0].value("seed", false));
    EXPECT_EQ(runShell(std::string("\"") + CATLAS_CLI + "\" verify \"" + scene + "\" \"" + out + "\" > /dev/null"), 0)
        << "SIG" << sig;
    std::filesystem::remove(out);
  }
}

std::vector<std::vector<std::string>> readTsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    size_t start = 0;
    for (size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1) cells.push_back(line.substr(start, tab - start));
    cells.push_back(line.substr(start));
    rows.push_back(cells);
  }
  return rows;
}

// --hypothesis-log: one line per tested hypothesis; every arc of the graph joins the two nodes of a
// feasible line, and every feasible line's nodes are joined by an arc.
TEST(GenerateCli, TheHypothesisLogHasALinePerHypothesisAndItsFeasibleOnesAreTheArcs) {
  const std::string dir = ::testing::TempDir() + "catlas_hypothesis_log_test";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/sphere.json", tsv = dir + "/hyps.tsv";
  const std::string scene = test::samplePath("sphere_on_slab/scene.yaml");
  ASSERT_EQ(runShell(std::string("\"") + CATLAS_CLI + "\" generate \"" + scene + "\" --threads 2 --out \"" + out +
                     "\" --hypothesis-log \"" + tsv + "\" > /dev/null"),
            0);
  std::ifstream in(out);
  const nlohmann::json g = nlohmann::json::parse(in);
  const auto rows = readTsv(tsv);
  ASSERT_GE(rows.size(), 2u);
  const std::vector<std::string> header{"from", "from_cf", "cf", "action", "feasible", "search", "motion", "to",
                                        "new_node", "analyse_calls", "seconds", "why_not"};
  EXPECT_EQ(rows[0], header);
  EXPECT_EQ(long(rows.size() - 1), g["stats"]["hypothesized"].get<long>());
  size_t feasible = 0, newNodes = 0;
  std::set<std::pair<int, int>> pairs;
  long calls = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_EQ(row.size(), header.size()) << "line " << r + 1;
    const int from = std::stoi(row[0]), to = std::stoi(row[7]);
    EXPECT_EQ(row[1], g["states"][size_t(from)]["cf"].get<std::string>()) << "line " << r + 1;
    calls += std::stol(row[9]);
    if (row[4] == "1") {
      ++feasible;
      newNodes += row[8] == "1";
      ASSERT_GE(to, 0) << "line " << r + 1;
      EXPECT_EQ(row[2], g["states"][size_t(to)]["cf"].get<std::string>()) << "line " << r + 1;
      EXPECT_FALSE(row[5].empty()) << "line " << r + 1;
      pairs.insert({std::min(from, to), std::max(from, to)});
      bool arc = false;  // arcs are undirected: the way back of an arc found first is not added again
      for (const auto& a : g["arcs"])
        arc |= std::minmax(a["from"].get<int>(), a["to"].get<int>()) == std::minmax(from, to);
      EXPECT_TRUE(arc) << "line " << r + 1 << ": no arc " << from << " - " << to;
    } else {
      EXPECT_EQ(to, -1) << "line " << r + 1;
      EXPECT_FALSE(row[11].empty()) << "line " << r + 1 << ": an infeasible hypothesis says why";
    }
  }
  EXPECT_EQ(pairs.size(), g["arcs"].size());
  EXPECT_GE(feasible, pairs.size());
  size_t seeds = 0;
  for (const auto& s : g["states"]) seeds += s.value("seed", false);
  EXPECT_EQ(newNodes, g["states"].size() - seeds);
  EXPECT_GT(calls, 0);
  EXPECT_LE(calls, g["stats"]["analyse_calls"].get<long>());  // the rest: seeds, connection tests
}

// A rare CF that realise's generic starts do not find (Example 2's curved edge eA0 and the elliptic
// face beside it both against the lower rim) seeds a run from the pose `catlas audit` printed for
// it, and a CF that holds only within tolerance keeps that pose; a malformed pose is an error naming
// the seed.
TEST(GenerateCli, ASeedWithAnAuditsPoseIsRealisedFromThere) {
  const std::string dir = ::testing::TempDir() + "catlas_seed_pose_test";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/g.json", err = dir + "/err.txt";
  const std::string scene = test::samplePath("example2/scene.yaml");
  const std::string cf = "{(eA0-P-eB1,1),(fA0-P-eB1,1)}";
  const std::string pose =  // as a 10⁵ audit printed it (eleventh session, --seed 2)
      "at pose 1.3931958560451196 -0.10914550735941506 -4.2951924067536478 -2.5144564380940655 -0.098477928514339841 "
      "-0.37259982511562229";
  auto generate = [&](const std::string& seed) {
    return runShell(std::string("\"") + CATLAS_CLI + "\" generate \"" + scene + "\" --seed \"" + seed +
                    "\" --threads 1 --time-limit 1 --out \"" + out + "\" > /dev/null 2> \"" + err + "\"");
  };
  auto written = [&] {
    std::ifstream in(out);
    return nlohmann::json::parse(in);
  };
  auto seedStates = [&] {
    const nlohmann::json g = written();  // kept: a range over written()["states"] would dangle
    int n = 0;
    for (const auto& s : g["states"]) n += s.value("seed", false) && s["cf"] == cf;
    return n;
  };
  ASSERT_EQ(generate(cf), 0);
  EXPECT_EQ(seedStates(), 0) << "realised without a pose: the test no longer shows what the pose adds";
  ASSERT_EQ(generate(cf + " " + pose), 0);
  EXPECT_EQ(seedStates(), 1);
  // A thin CF (the flat face fA2 on the upper rim, its curved edge eA2 on the wall: state 62 of the
  // audit-seeded graph) that realise finds neither from its generic starts nor from its pose: the
  // audit's pose itself, where it holds, is the seed state's. (This test's CF until the thirtieth
  // session, the straight edge eA1 on the lower rim with its end vertex on the wall, now reads as the
  // edge's line along the wall, which it lies within eps of.)
  const std::string thin = "{(eA2-P-fB1,1),(fA2-P-eB0,1)}";
  const std::string exact = thin + " at pose 3.1016847576302853 -0.95134323112172603 6.4931784285799381 "
                                   "0.19568646334015918 0.0087122720436108633 0.093430784207890055";
  ASSERT_EQ(generate(exact), 0);
  {
    const nlohmann::json g = written();
    ASSERT_FALSE(g["states"].empty());
    EXPECT_EQ(g["states"][0]["cf"], thin);
    EXPECT_TRUE(g["states"][0].value("seed", false));
  }
  EXPECT_EQ(generate(cf + " at pose 1 2 x 4 5 6"), 2);
  std::ifstream e(err);
  const std::string message((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("--seed"), std::string::npos) << message;
  EXPECT_NE(message.find("'x' is not a number"), std::string::npos) << message;
}

// `catlas classify` at the torus lying flat: one PC, said to stand for a curve of contact, in the
// text and the JSON; tilted it is an ordinary point contact, with no such word.
// A graph grown from automatic seeds on a scene with none resumes without seeds: its states hold
// them (it was refused with "no seeds", the thirtieth session's cone in the V-groove).
TEST(GenerateCli, AGraphFromAutomaticSeedsResumesWithoutSeeds) {
  const std::string dir = ::testing::TempDir() + "catlas_resume_auto_test";
  std::filesystem::create_directories(dir);
  const std::string scene = dir + "/scene.yaml", first = dir + "/g.json", resumed = dir + "/g2.json";
  {
    std::ofstream out(scene);
    out << "name: sphere on a slab, no seeds\nA: " << test::samplePath("sphere_on_slab/sphere.yaml")
        << "\nB: " << test::samplePath("sphere_on_slab/slab.yaml") << "\n";
  }
  const std::string cli = std::string("\"") + CATLAS_CLI + "\" generate \"" + scene + "\" --threads 1 ";
  ASSERT_EQ(runShell(cli + "> /dev/null 2>&1"), 2) << "a scene without seeds and no --seed is refused";
  ASSERT_EQ(runShell(cli + "--auto-seeds 1 --time-limit 1 --out \"" + first + "\" > /dev/null 2>&1"), 0);
  ASSERT_EQ(runShell(cli + "--resume \"" + first + "\" --out \"" + resumed + "\" > /dev/null 2>&1"), 0);
  std::ifstream a(first), b(resumed);
  const nlohmann::json g = nlohmann::json::parse(a), h = nlohmann::json::parse(b);
  ASSERT_FALSE(g["states"].empty());
  EXPECT_GE(h["states"].size(), g["states"].size());
  EXPECT_FALSE(h["stats"].value("cancelled", true));
  EXPECT_EQ(h["states"][0]["cf"], g["states"][0]["cf"]);
  EXPECT_TRUE(h["states"][0].value("seed", false));
}

TEST(ClassifyCli, SaysWhenAContactIsACurve) {
  const std::string dir = ::testing::TempDir() + "catlas_classify_test";
  std::filesystem::create_directories(dir);
  const std::string scene = test::samplePath("torus_on_slab/scene.yaml"), text = dir + "/flat.txt", js = dir + "/flat.json";
  const std::string cli = std::string("\"") + CATLAS_CLI + "\" classify \"" + scene + "\" --pose ";
  ASSERT_EQ(runShell(cli + "\"0 0 0.5 0 0 0\" > \"" + text + "\""), 0);
  ASSERT_EQ(runShell(cli + "\"0 0 0.5 0 0 0\" --json > \"" + js + "\""), 0);
  std::ifstream t(text);
  const std::string out((std::istreambuf_iterator<char>(t)), std::istreambuf_iterator<char>());
  EXPECT_NE(out.find("cf {(fA0-P-fB0,1)}"), std::string::npos) << out;
  EXPECT_NE(out.find("one point of a curve of contact"), std::string::npos) << out;
  std::ifstream j(js);
  const nlohmann::json an = nlohmann::json::parse(j);
  EXPECT_EQ(an["cf"], "{(fA0-P-fB0,1)}");
  ASSERT_EQ(an["contacts"].size(), 1u);
  EXPECT_EQ(an["contacts"][0].value("along_curve", false), true);
  // Tilted by 0.3 rad about x and lowered onto the slab: one point of its own.
  ASSERT_EQ(runShell(cli + "\"-8.87403e-05 4.91477e-05 1.08922 0.299049 0.000456854 6.92627e-05\" --json > \"" + js + "\""), 0);
  std::ifstream k(js);
  const nlohmann::json tilted = nlohmann::json::parse(k);
  EXPECT_EQ(tilted["cf"], "{(fA0-P-fB0,1)}");
  ASSERT_EQ(tilted["contacts"].size(), 1u);
  EXPECT_FALSE(tilted["contacts"][0].contains("along_curve"));
}

// `catlas realise` reports the DOF of the realised CF at its pose: the peg standing on the hole's
// bottom against its wall keeps 2 (round the wall, and its spin), where counting each PC alone
// gives 0 (the plane contact already holds the axes parallel); the cube's edge along the drum has
// 3, a line of a cylinder being one of its rulings.
TEST(RealiseCli, ReportsTheDofAtTheRealisedPose) {
  const std::string dir = ::testing::TempDir() + "catlas_realise_test";
  std::filesystem::create_directories(dir);
  const std::string js = dir + "/realised.json";
  struct Case { const char* scene; const char* cf; int dof; };
  for (const Case& c : {Case{"peg_in_hole/scene.yaml", "{(fA0-L-fB2,1),(fA1-PL-fB3,1)}", 2},
                        Case{"cube_on_drum/scene.yaml", "{(eA4-L-fB0,1)}", 3}}) {
    ASSERT_EQ(runShell(std::string("\"") + CATLAS_CLI + "\" realise \"" + test::samplePath(c.scene) + "\" --cf \"" + c.cf +
                       "\" --json > \"" + js + "\""), 0) << c.cf;
    std::ifstream j(js);
    const nlohmann::json r = nlohmann::json::parse(j);
    EXPECT_EQ(r["cf"], c.cf);
    EXPECT_EQ(r["realised"], true);
    EXPECT_EQ(r["dof"], c.dof) << c.cf;
  }
}

// A CF no pose reads (contact/never_read.h), as a CF App. A rules out: an error naming the CF and
// why, exit code 2, before any search.
TEST(RealiseCli, ACfNoPoseReadsIsAnErrorThatSaysWhy) {
  const std::string dir = ::testing::TempDir() + "catlas_realise_test";
  std::filesystem::create_directories(dir);
  const std::string err = dir + "/never.txt";
  ASSERT_EQ(runShell(std::string("\"") + CATLAS_CLI + "\" realise \"" + test::samplePath("example3/scene.yaml") +
                     "\" --cf \"{(vA1-P-fB1,1),(vA1-P-fB3,1)}\" 2> \"" + err + "\""), 2);
  std::ifstream e(err);
  const std::string text((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("{(vA1-P-fB1,1),(vA1-P-fB3,1)}"), std::string::npos) << text;
  EXPECT_NE(text.find("no pose reads it: vA1 is in 2 PCs"), std::string::npos) << text;
}

}  // namespace
}  // namespace catlas
