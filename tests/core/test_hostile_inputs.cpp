// Hostile text input (robustness issue): formulas nested 10^4 and 10^5 deep, megabyte formulas, YAML
// and JSON nested far deeper than any real file. Each either works or is refused with an InputError
// naming the file; none may overflow the stack or take unbounded memory. The worker threads of the GUI
// and of parallel generation have the default 8 MiB stacks, so deep recursion would crash them first:
// these run on such a thread.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <string>
#include <thread>

#include "contact/contact_formation.h"
#include "geometry/expression.h"
#include "io/graph_json.h"
#include "test_helpers.h"

namespace catlas {
namespace {

std::string nested(const std::string& open, const std::string& inner, const std::string& close, int depth) {
  std::string s;
  s.reserve(depth * (open.size() + close.size()) + inner.size());
  for (int k = 0; k < depth; ++k) s += open;
  s += inner;
  for (int k = 0; k < depth; ++k) s += close;
  return s;
}

std::string objectWithX(const std::string& x) {
  return "faces:\n  - name: fA0\n    x: \"" + x + "\"\n    y: sin(u)*sin(v)\n    z: cos(v)\n    u: [0, 2*pi]\n    v: [0, pi]\n";
}

// Loads text as an object on a fresh thread; "" when it loads, else the InputError's message. Any other
// outcome fails the test (an escaped exception) or the process (a crash).
std::string loadOnWorkerThread(const std::string& text) {
  std::string outcome = "not run";
  std::thread worker([&] {
    try {
      (void)loadObjectText(text, "A", "hostile.yaml");
      outcome.clear();
    } catch (const InputError& e) {
      outcome = formatInputError(e.where(), e.message());
    } catch (const std::exception& e) {
      outcome = std::string("escaped exception: ") + e.what();
    }
  });
  worker.join();
  EXPECT_EQ(outcome.rfind("escaped", 0), std::string::npos) << outcome;
  return outcome;
}

long peakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

// Refused by muparser ("Expression too long"), with a message that names the file, line and face and
// quotes only the head of the 20 000-character formula.
TEST(HostileInputs, FormulaNestedTenThousandDeep) {
  const std::string outcome = loadOnWorkerThread(objectWithX(nested("(", "cos(u)*sin(v)", ")", 10000)));
  EXPECT_EQ(outcome.rfind("hostile.yaml:3: face fA0: ", 0), 0u) << outcome.substr(0, 300);
  EXPECT_NE(outcome.find("too long"), std::string::npos) << outcome.substr(0, 300);
  EXPECT_LT(outcome.size(), 1200u);
}

// Within muparser's length limit, 500 levels of brackets are fine: the same sphere loads.
TEST(HostileInputs, FormulaNestedFiveHundredDeepLoads) {
  EXPECT_EQ(loadOnWorkerThread(objectWithX(nested("(", "cos(u)*sin(v)", ")", 500))), "");
}

TEST(HostileInputs, FormulaNestedAHundredThousandDeepIsRefusedOrLoads) {
  const std::string outcome = loadOnWorkerThread(objectWithX(nested("sin(", "u", ")", 100000)));
  if (!outcome.empty()) {
    EXPECT_NE(outcome.find("hostile.yaml"), std::string::npos) << outcome.substr(0, 300);
  }
  EXPECT_LT(outcome.size(), 1200u);
}

TEST(HostileInputs, MegabyteFormula) {
  std::string sum = "cos(u)*sin(v)";
  while (sum.size() < (1u << 20)) sum += "+0*u";
  const long before = peakRssMiB();
  const std::string outcome = loadOnWorkerThread(objectWithX(sum));
  if (!outcome.empty()) {
    EXPECT_NE(outcome.find("hostile.yaml"), std::string::npos) << outcome.substr(0, 300);
  }
  EXPECT_LT(outcome.size(), 1200u);
  EXPECT_LT(peakRssMiB() - before, 1024) << "a 1 MiB formula may not take gigabytes";
}

TEST(HostileInputs, YamlNestedTenThousandDeep) {
  const std::string outcome = loadOnWorkerThread("faces: " + nested("[", "1", "]", 10000) + "\n");
  EXPECT_NE(outcome.find("hostile.yaml"), std::string::npos) << outcome;
  const std::string maps = loadOnWorkerThread("faces: " + nested("{a: ", "1", "}", 10000) + "\n");
  EXPECT_NE(maps.find("hostile.yaml"), std::string::npos) << maps;
}

TEST(HostileInputs, GraphJsonNestedAHundredThousandDeep) {
  const Scene s = test::loadSample("sphere_on_slab");
  std::string outcome = "not run";
  std::thread worker([&] {
    const nlohmann::json j = nlohmann::json::parse(
        "{\"states\": [{\"cf\": " + nested("[", "1", "]", 100000) + "}]}", nullptr, false);
    try {
      (void)graphFromJson(j, s.a, s.b, "hostile.graph.json");
      outcome.clear();
    } catch (const InputError& e) {
      outcome = formatInputError(e.where(), e.message());
    }
  });
  worker.join();
  EXPECT_NE(outcome.find("hostile.graph.json"), std::string::npos) << outcome;
}

TEST(HostileInputs, ContactFormationTextOfAMillionPCs) {
  const Scene s = test::loadSample("sphere_on_slab");
  std::string text = "{";
  for (int k = 0; k < 1000000; ++k) text += k ? ",(fA0-P-fB0,1)" : "(fA0-P-fB0,1)";
  text += "}";
  // The same PC listed again adds up its count: one entry, count 10^6.
  const ContactFormation cf = parseContactFormation(text, s.a, s.b);
  ASSERT_EQ(cf.entries().size(), 1u);
  EXPECT_EQ(cf.text(s.a, s.b), "{(fA0-P-fB0,1000000)}");
  EXPECT_THROW(parseContactFormation("{(fA0-P-fB0,99999999999999999999)}", s.a, s.b), InputError);
}

}  // namespace
}  // namespace catlas
