// JetProgram: exact value and first/second derivatives of formulas, checked against hand-written
// derivatives; the muparser cross-check that keeps formulas outside the subset on finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "geometry/expression.h"
#include "geometry/jet_program.h"

namespace catlas {
namespace {

using Fn = std::function<double(double, double)>;

// Second-order central differences of a hand-written function, as an independent reference.
Jet2 numericJet(const Fn& f, double u, double v) {
  const double h = 1e-4;
  Jet2 j;
  j.f = f(u, v);
  j.fu = (f(u + h, v) - f(u - h, v)) / (2 * h);
  j.fv = (f(u, v + h) - f(u, v - h)) / (2 * h);
  j.fuu = (f(u + h, v) - 2 * j.f + f(u - h, v)) / (h * h);
  j.fvv = (f(u, v + h) - 2 * j.f + f(u, v - h)) / (h * h);
  j.fuv = (f(u + h, v + h) - f(u + h, v - h) - f(u - h, v + h) + f(u - h, v - h)) / (4 * h * h);
  return j;
}

void expectJetNear(const Jet2& a, const Jet2& b, double tol) {
  EXPECT_NEAR(a.f, b.f, 1e-12 * std::max(1.0, std::abs(b.f)));
  EXPECT_NEAR(a.fu, b.fu, tol);
  EXPECT_NEAR(a.fv, b.fv, tol);
  EXPECT_NEAR(a.fuu, b.fuu, 100 * tol);
  EXPECT_NEAR(a.fuv, b.fuv, 100 * tol);
  EXPECT_NEAR(a.fvv, b.fvv, 100 * tol);
}

TEST(JetProgram, ExactDerivativesOfASphereFormula) {
  // x = 2 cos u sin v: every derivative by hand.
  const auto p = JetProgram::compile("2*cos(u)*sin(v)", {});
  ASSERT_TRUE(p.has_value());
  const double u = 0.7, v = 1.1;
  const Jet2 j = p->jet(u, v);
  EXPECT_DOUBLE_EQ(j.f, 2 * std::cos(u) * std::sin(v));
  EXPECT_DOUBLE_EQ(j.fu, -2 * std::sin(u) * std::sin(v));
  EXPECT_DOUBLE_EQ(j.fv, 2 * std::cos(u) * std::cos(v));
  EXPECT_DOUBLE_EQ(j.fuu, -2 * std::cos(u) * std::sin(v));
  EXPECT_DOUBLE_EQ(j.fuv, -2 * std::sin(u) * std::cos(v));
  EXPECT_DOUBLE_EQ(j.fvv, -2 * std::cos(u) * std::sin(v));
}

TEST(JetProgram, PowersWithConstantExponentsAtZero) {
  // v^2 at v = 0: 0, 0, 2 — no 0 * inf from the exponent's lower powers.
  const auto p = JetProgram::compile("3*v^2 + 2", {});
  ASSERT_TRUE(p.has_value());
  const Jet2 j = p->jet(0.5, 0.0);
  EXPECT_EQ(j.f, 2.0);
  EXPECT_EQ(j.fv, 0.0);
  EXPECT_EQ(j.fvv, 6.0);
  EXPECT_EQ(j.fuu, 0.0);
  const auto q = JetProgram::compile("u^1", {});
  ASSERT_TRUE(q.has_value());
  const Jet2 k = q->jet(0.0, 0.0);
  EXPECT_EQ(k.fu, 1.0);
  EXPECT_EQ(k.fuu, 0.0);
}

// Found by fuzz_formula: with a varying exponent, a^b at a <= 0 has the value muparser gives it (0^0 = 1,
// (-2)^2 = 4), not exp(b log a) = NaN; exponents that are constant there keep x^c's derivatives.
TEST(JetProgram, VariableExponentsAtZeroAndNegativeBases) {
  const auto p = JetProgram::compile("4*v^v - 0^2^4^2", {});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->jet(0, 0).f, 4.0);
  EXPECT_EQ(p->jet1(0, 0).f, 4.0);
  const auto q = JetProgram::compile("(u-3)^(v+2)", {});
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->jet(1, 0).f, 4.0);  // (-2)^2
  EXPECT_TRUE(std::isnan(q->jet(1, 0).fv)) << "no real derivative in the exponent at a negative base";
  const auto r = JetProgram::compile("u^(2+0*v)", {});
  ASSERT_TRUE(r.has_value());
  EXPECT_DOUBLE_EQ(r->jet(-1.5, 0.3).fu, -3.0);  // d/du u^2 at a negative base
  EXPECT_DOUBLE_EQ(r->jet1(-1.5, 0.3).fu, -3.0);
  const Expression e("4*v^v - 0^2^4^2", {});
  EXPECT_EQ(e(0, 0), e.jet(0, 0).f);
}

TEST(JetProgram, EveryFunctionAgainstNumericDerivatives) {
  struct Case {
    const char* text;
    Fn f;
  };
  const std::vector<Case> cases = {
      {"sin(u*v)", [](double u, double v) { return std::sin(u * v); }},
      {"cos(u-v)", [](double u, double v) { return std::cos(u - v); }},
      {"tan(0.3*u+0.2*v)", [](double u, double v) { return std::tan(0.3 * u + 0.2 * v); }},
      {"asin(0.3*u*v)", [](double u, double v) { return std::asin(0.3 * u * v); }},
      {"acos(0.2*u+0.1*v)", [](double u, double v) { return std::acos(0.2 * u + 0.1 * v); }},
      {"atan(u/v)", [](double u, double v) { return std::atan(u / v); }},
      {"sinh(u)*cosh(v)", [](double u, double v) { return std::sinh(u) * std::cosh(v); }},
      {"tanh(u*v)", [](double u, double v) { return std::tanh(u * v); }},
      {"exp(-u*u-v)", [](double u, double v) { return std::exp(-u * u - v); }},
      {"log(1+u*u+v*v)", [](double u, double v) { return std::log(1 + u * u + v * v); }},
      {"ln(2+u)+log2(3+v)+log10(4+u*v)",
       [](double u, double v) { return std::log(2 + u) + std::log2(3 + v) + std::log10(4 + u * v); }},
      {"sqrt(1+u*u*v)", [](double u, double v) { return std::sqrt(1 + u * u * v); }},
      {"abs(u-2*v)", [](double u, double v) { return std::abs(u - 2 * v); }},
      {"u^v", [](double u, double v) { return std::pow(u, v); }},
      {"(u+1)/(v*v+1)", [](double u, double v) { return (u + 1) / (v * v + 1); }},
      {"-u^2", [](double u, double) { return -(u * u); }},
      {"2^-u", [](double u, double) { return std::pow(2.0, -u); }},
      {"u*-v", [](double u, double v) { return u * -v; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const auto p = JetProgram::compile(c.text, {});
    ASSERT_TRUE(p.has_value());
    for (const auto& [u, v] : {std::pair{0.8, 1.3}, std::pair{1.7, 0.4}}) expectJetNear(p->jet(u, v), numericJet(c.f, u, v), 1e-7);
  }
}

TEST(JetProgram, ConstantsAndPi) {
  const auto p = JetProgram::compile("r*cos(u) + 7/24*pi", {{"r", 1.5}});
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->value(0.0, 0.0), 1.5 + 7.0 / 24 * M_PI);
}

TEST(JetProgram, FormulasOutsideTheSubsetHaveNoProgram) {
  for (const char* text : {"u > 0 ? 1 : 2", "min(u, v)", "sign(u)", "u w", "sin u", "(u", "unknown*u", ""})
    EXPECT_FALSE(JetProgram::compile(text, {}).has_value()) << text;
}

TEST(Expression, AgreesWithMuparserAndFallsBackOutsideTheSubset) {
  // In the subset: exact jets, and the same values as muparser (the cross-check passed).
  const Expression e("3*v*cos(u) - u^2^0.5 / 2", {});
  EXPECT_TRUE(e.hasJet());
  EXPECT_NEAR(e(1.2, 0.5), 3 * 0.5 * std::cos(1.2) - std::pow(1.2, std::pow(2, 0.5)) / 2, 1e-14);
  // muparser-only syntax still works through muparser.
  const Expression t("u > 0 ? v : -v", {});
  EXPECT_FALSE(t.hasJet());
  EXPECT_EQ(t(1.0, 2.0), 2.0);
  EXPECT_EQ(t(-1.0, 2.0), -2.0);
  const Expression m("max(u, v)", {});
  EXPECT_FALSE(m.hasJet());
  EXPECT_EQ(m(1.0, 3.0), 3.0);
  // A copy carries its program.
  const Expression c = e;
  EXPECT_TRUE(c.hasJet());
  EXPECT_EQ(c(0.3, 0.4), e(0.3, 0.4));
}

}  // namespace
}  // namespace catlas
