// Bad input: every error names the file, the line, the face and (where there is one) the formula, both
// in the InputError the loaders throw and on the command line (`catlas inspect`, exit code 2). The small
// fixture files live in tests/fixtures/ so that the line numbers asserted here stay put.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "contact/pose.h"
#include "test_helpers.h"

namespace catlas {
namespace {

std::string fixture(const std::string& name) { return std::string(CATLAS_FIXTURES_DIR) + "/" + name; }

struct CliResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

CliResult runCatlas(const std::string& args) {
  const std::string cmd = std::string("'") + CATLAS_CLI + "' " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) r.output.append(buf, n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  return r;
}

CliResult runInspect(const std::string& path) { return runCatlas("inspect '" + path + "'"); }

// What one bad file must produce.
struct Expected {
  std::string file;      // InputLocation::file, and the start of the message
  int line = 0;          // InputLocation::line (0: none)
  std::string element;   // InputLocation::element, e.g. "face fA0" ("" : none)
  std::string formula;   // InputLocation::formula, e.g. "z = 2*w" ("" : none)
  std::vector<std::string> mentions;  // further text the message must contain
};

InputError catchInputError(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return InputError({}, e.what());
  }
  ADD_FAILURE() << "the bad input was accepted";
  return InputError({}, "accepted");
}

// Checks the exception from load() and the CLI's report on path against what is expected.
void expectRejected(const std::string& path, const std::function<void()>& load, const Expected& x) {
  const InputError e = catchInputError(load);
  const std::string msg = e.what();
  SCOPED_TRACE(msg);
  EXPECT_EQ(e.where().file, x.file);
  EXPECT_EQ(e.where().line, x.line);
  EXPECT_EQ(e.where().element, x.element);
  EXPECT_EQ(e.where().formula, x.formula);
  // The message reads "file:line: element: 'formula': what went wrong".
  std::string head = x.file;
  if (x.line > 0) head.append(":").append(std::to_string(x.line));
  head.append(": ");
  if (!x.element.empty()) head.append(x.element).append(": ");
  if (!x.formula.empty()) head.append("'").append(x.formula).append("': ");
  EXPECT_EQ(msg.rfind(head, 0), 0u) << "expected the message to start with: " << head;
  for (const std::string& m : x.mentions) EXPECT_NE(msg.find(m), std::string::npos) << "missing: " << m;
  // The command line prints the same message and exits with 2.
  const CliResult cli = runInspect(path);
  EXPECT_EQ(cli.exitCode, 2) << cli.output;
  EXPECT_NE(cli.output.find("catlas: error: " + msg), std::string::npos) << cli.output;
}

void expectObjectRejected(const std::string& path, const Expected& x) {
  expectRejected(path, [&] { loadObjectFile(path, "A"); }, x);
}

TEST(BadInput, YamlSyntaxError) {
  const std::string f = fixture("bad_syntax.yaml");
  expectObjectRejected(f, {f, 10, "", "", {"YAML syntax error"}});
}

TEST(BadInput, UnknownFormulaVariable) {
  const std::string f = fixture("bad_unknown_variable.yaml");
  expectObjectRejected(f, {f, 7, "face fA0", "z = 2*w", {"\"w\"", "formulas may use u, v, pi"}});
}

TEST(BadInput, DivisionByZeroOnTheDomain) {
  // The builder's finiteness check samples a 17 x 17 grid of the rectangle, which includes v = 0.5.
  // The line is the face's (the builder checks whole patches).
  const std::string f = fixture("bad_division_by_zero.yaml");
  expectObjectRejected(f, {f, 4, "face fA0", "z = 1/(v-0.5)", {"not a finite number", "v=0.5", "division by zero"}});
}

TEST(BadInput, NotANumberOnTheDomain) {
  const std::string f = fixture("bad_nan.yaml");
  expectObjectRejected(f, {f, 4, "face fA0", "z = sqrt(v-2)", {"not a finite number", "outside the formula's domain"}});
}

TEST(BadInput, EmptyRange) {
  const std::string f = fixture("bad_empty_range.yaml");
  expectObjectRejected(f, {f, 8, "face fA0", "", {"range u [1, 1] is empty"}});
}

TEST(BadInput, ReversedRange) {
  const std::string f = fixture("bad_reversed_range.yaml");
  expectObjectRejected(f, {f, 9, "face fA0", "", {"range v [3.14159, 0] is reversed"}});
}

TEST(BadInput, FaceThatDoesNotCloseTheSolid) {
  // App. C's Example 2 object B as printed: the cylinder fB1 (z in [0, 5]) and the paraboloid fB2
  // (rim at z = -3) leave a gap. The error names the open boundary of fB1 at z = 0 and fB2's rim.
  const std::string f = test::samplePath("fixtures/example2_object_b_as_printed.yaml");
  expectObjectRejected(f, {f, 12, "face fB1", "",
                           {"the solid is not closed", "boundary v=0", "also face fB2 boundary v=1", "-3)"}});
}

// Count options of the command line: a whole number in range, or exit 2 naming the option and value
// (before any generation starts).
TEST(BadInput, CountOptionsMustBeWholeNumbersInRange) {
  std::string scene = test::samplePath("sphere_on_slab/scene.yaml");
  scene.insert(0, 1, '\'').push_back('\'');
  for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--complete", "-5"}, {"--complete-rounds", "0"}, {"--complete-rounds", "1.5"}, {"--M", "0"},
           {"--threads", "-1"}, {"--N", "abc"}, {"--complete-settle", "-1"}, {"--complete-settle", "0.5"}}) {
    const CliResult r = runCatlas("generate " + scene + " " + option + " " + value);
    EXPECT_EQ(r.exitCode, 2) << option << " " << value << ": " << r.output;
    EXPECT_NE(r.output.find(option + ": '" + value + "'"), std::string::npos) << r.output;
  }
  const CliResult r = runCatlas("audit " + scene + " no_graph.json --samples 0");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("needs a whole number of at least 1"), std::string::npos) << r.output;
  const CliResult settle = runCatlas("audit " + scene + " no_graph.json --settle -2");
  EXPECT_EQ(settle.exitCode, 2);
  EXPECT_NE(settle.output.find("--settle: '-2'"), std::string::npos) << settle.output;
}

// generate --resume: the geometry's parameters are the graph file's; giving one anew is refused, and
// a graph file that does not exist is named.
TEST(BadInput, ResumeRefusesNewGenerationParametersAndNamesAMissingGraph) {
  std::string scene = test::samplePath("sphere_on_slab/scene.yaml");
  scene.insert(0, 1, '\'').push_back('\'');
  const CliResult fixed = runCatlas("generate " + scene + " --resume partial.json --angular-step 0.1");
  EXPECT_EQ(fixed.exitCode, 2) << fixed.output;
  EXPECT_NE(fixed.output.find("--resume takes --angular-step from the graph file's parameters"), std::string::npos) << fixed.output;
  const CliResult missing = runCatlas("generate " + scene + " --resume no_such_partial.json");
  EXPECT_EQ(missing.exitCode, 2) << missing.output;
  EXPECT_NE(missing.output.find("no_such_partial.json"), std::string::npos) << missing.output;
  const CliResult alone = runCatlas("generate " + scene + " --drop-stale");
  EXPECT_EQ(alone.exitCode, 2) << alone.output;
  EXPECT_NE(alone.output.find("--drop-stale is for --resume"), std::string::npos) << alone.output;
}

TEST(BadInput, MissingFile) {
  const std::string f = fixture("no_such_file.yaml");
  expectObjectRejected(f, {f, 0, "", "", {"cannot open the file"}});
}

// The pose rows of test and benchmark fixtures: a short row names the file, its line and the pose.
TEST(BadInput, APoseRowThatIsShortNamesItsLine) {
  const std::string path = ::testing::TempDir() + "short_row.poses";
  {
    std::ofstream out(path);
    out << "# two poses\n1 0 0 0 0 1 0 0 0 0 1 0\n\n1 0 0 0 0 1 0 0 0 0 1\n";
  }
  try {
    readPoseRows(path);
    FAIL() << "a short row was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.where().element, "pose 2");
  }
  EXPECT_THROW(readPoseRows(path + ".missing"), InputError);
  std::ofstream(path) << "1 0 0 0 0 1 0 0 0 0 1 2\n";
  EXPECT_EQ(readPoseRows(path).at(0).translation().z(), 2);
}

// A graph file's apart pairs (graph-format.md): one naming one state twice, or a state that is not
// there, is refused with its file and the pair named, exit code 2.
TEST(BadInput, AnApartPairMustNameTwoStatesOfTheGraph) {
  const std::string scene = test::samplePath("sphere_on_slab/scene.yaml");
  std::ifstream in(std::string(CATLAS_SAMPLES_DIR) + "/../docs/results/sphere_on_slab.graph.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  const size_t close = text.rfind('}');
  for (const char* pair : {R"({"a": 0, "b": 0, "budget": 5})", R"({"a": 0, "b": 99999, "budget": 5})"}) {
    const std::string path = ::testing::TempDir() + "bad_apart.json";
    std::ofstream(path) << text.substr(0, close) << R"(, "apart": [)" << pair << "]}\n";
    const CliResult r = runCatlas("verify '" + scene + "' '" + path + "'");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(path + ": apart 0: an apart pair names two different state ids"), std::string::npos) << r.output;
  }
}

TEST(BadInput, UnknownKeyTypo) {
  const std::string f = fixture("bad_unknown_key.yaml");
  expectObjectRejected(f, {f, 10, "face fA0", "", {"unknown key 'flp'", "flip"}});
}

TEST(BadInput, SceneReferringToAMissingObjectFile) {
  const std::string f = fixture("bad_scene_missing_object.yaml");
  // Reported at the scene's line naming object B, quoting the path it tried (relative to the scene).
  expectRejected(f, [&] { loadSceneFile(f); },
                 {f, 4, "object B", "", {fixture("no_such_object.yaml") + ": cannot open the file"}});
}

// Typos elsewhere than on a single-patch face are rejected too (they used to be ignored silently).
constexpr const char* kSphereFace =
    "  - name: fA0\n"
    "    x: cos(u)*sin(v)\n"
    "    y: sin(u)*sin(v)\n"
    "    z: cos(v)\n"
    "    u: [0, 2*pi]\n"
    "    v: [0, pi]\n";

InputError objectTextError(const std::string& text) {
  return catchInputError([&] { loadObjectText(text, "A", "inline.yaml"); });
}

TEST(BadInput, TyposInHintsAndPatchLists) {
  {
    const InputError e = objectTextError(std::string("faces:\n") + kSphereFace + "vertices:\n  - {name: vA0, att: [0, 0, 1]}\n");
    EXPECT_EQ(e.where().line, 9) << e.what();
    EXPECT_EQ(e.where().element, "vertex vA0");
    EXPECT_NE(std::string(e.what()).find("unknown key 'att'"), std::string::npos) << e.what();
  }
  {
    const InputError e = objectTextError(std::string("faces:\n") + kSphereFace + "edges:\n  - {name: eA0, faces: [fA0, fA0], naer: [0, 0, 1]}\n");
    EXPECT_EQ(e.where().element, "edge eA0");
    EXPECT_NE(std::string(e.what()).find("unknown key 'naer'"), std::string::npos) << e.what();
  }
  {
    // On a face with a 'patches' list, formulas belong to the patches: a stray key on the face is an error.
    const InputError e = objectTextError(
        "faces:\n  - name: fA0\n    flip: true\n    patches:\n"
        "      - {x: cos(u)*sin(v), y: sin(u)*sin(v), z: cos(v), u: [0, 2*pi], v: [0, pi]}\n");
    EXPECT_EQ(e.where().line, 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown key 'flip' (expected one of: name, patches)"), std::string::npos) << e.what();
  }
  {
    const InputError e = objectTextError(
        "faces:\n  - name: fA0\n    patches:\n"
        "      - {x: cos(u)*sin(v), y: sin(u)*sin(v), z: cos(v), u: [0, 2*pi], v: [0, pi], patches: []}\n");
    EXPECT_EQ(e.where().element, "face fA0 patch 0");
    EXPECT_NE(std::string(e.what()).find("unknown key 'patches'"), std::string::npos) << e.what();
  }
}

TEST(BadInput, FlipMustBeABoolean) {
  const InputError e = objectTextError(std::string("faces:\n") + kSphereFace + "    flip: maybe\n");
  EXPECT_EQ(e.where().line, 8) << e.what();
  EXPECT_EQ(e.where().element, "face fA0");
  EXPECT_NE(std::string(e.what()).find("flip must be true or false"), std::string::npos) << e.what();
}

TEST(BadInput, PerFaceStepsMustBePositive) {
  const std::string sphere = fixture("sphere.yaml");
  const std::string scene = "A: " + sphere + "\nB: " + sphere + "\nsteps:\n  faces:\n    fA0: {parametric: 0}\n";
  const InputError e = catchInputError([&] { loadSceneText(scene, "inline_scene.yaml", CATLAS_FIXTURES_DIR); });
  EXPECT_EQ(e.where().file, "inline_scene.yaml");
  EXPECT_EQ(e.where().line, 5) << e.what();
  EXPECT_EQ(e.where().element, "steps for face fA0");
  EXPECT_NE(std::string(e.what()).find("parametric step must be positive"), std::string::npos) << e.what();
}

TEST(BadInput, TheValidFixtureLoads) {
  // The fixtures differ from this valid sphere by the one mistake each: the errors are theirs.
  const Object o = loadObjectFile(fixture("sphere.yaml"), "A");
  EXPECT_EQ(o.faces.size(), 1u);
  EXPECT_TRUE(o.edges.empty());
  const CliResult cli = runInspect(fixture("sphere.yaml"));
  EXPECT_EQ(cli.exitCode, 0) << cli.output;
}

}  // namespace
}  // namespace catlas
