// libFuzzer target: the formula evaluator. Differential: where a formula compiles to a JetProgram
// (exact derivatives), its value must agree with muparser's at a few (u, v), since generation trusts
// the program and only muparser checked the text.
#include <cmath>

#include "fuzz_common.h"
#include "geometry/expression.h"

namespace {

bool agree(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) == std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= 1e-9 * (1 + std::abs(a) + std::abs(b));
}

void checkFormula(const std::string& text) {
  const catlas::Constants constants{{"R", 1.5}, {"h", 2.0}};
  catlas::Expression e(text, constants);  // std::invalid_argument on bad text: caught by the caller
  if (!e.hasJet()) return;
  static const double samples[][2] = {{0.0, 0.0}, {0.3, 0.7}, {1.0, 1.0}, {-2.5, 3.25}, {6.2, -0.01}};
  for (const auto& uv : samples) {
    const double mu = e(uv[0], uv[1]);
    const catlas::Jet2 j = e.jet(uv[0], uv[1]);
    const catlas::Jet1 j1 = e.jet1(uv[0], uv[1]);
    if (!agree(mu, j.f) || !agree(mu, j1.f)) {
      std::fprintf(stderr, "formula '%s' at (%g,%g): muparser %.17g, jet %.17g, jet1 %.17g\n", text.c_str(),
                   uv[0], uv[1], mu, j.f, j1.f);
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = catlas::fuzz::asText(data, size);
  try {
    checkFormula(text);
  } catch (const std::invalid_argument&) {
    // muparser rejected the text with a message: the documented outcome.
  }
  try {
    (void)catlas::evaluateConstant(text, {{"r", 1.5}});
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
