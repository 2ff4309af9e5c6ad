#pragma once
// A scalar formula in the parameters u and v (and named constants), compiled once by muparser, which
// checks it and reports errors. Formulas in the arithmetic subset are also compiled to a JetProgram
// (value plus exact derivatives), cross-checked against muparser at compile time; evaluation then runs
// that program. Not thread-safe (muparser binds u and v to shared storage): each thread works on its
// own copy of an Object.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "geometry/jet_program.h"

namespace mu { class Parser; }

namespace catlas {

using Constants = std::map<std::string, double>;

class Expression {
 public:
  // Throws std::invalid_argument with muparser's message (unknown variable, syntax error) on bad text.
  Expression(const std::string& text, const Constants& constants);
  Expression(const Expression& other);
  Expression& operator=(const Expression& other);
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  ~Expression();

  double operator()(double u, double v) const;
  // Exact derivatives, when the formula compiled to a JetProgram (else callers use finite differences).
  bool hasJet() const { return program_.has_value(); }
  Jet2 jet(double u, double v) const { return program_->jet(u, v); }
  Jet1 jet1(double u, double v) const { return program_->jet1(u, v); }
  const std::string& text() const { return text_; }

 private:
  void compile();
  void compileProgram();
  std::string text_;
  Constants constants_;
  std::unique_ptr<mu::Parser> parser_;
  std::unique_ptr<double[]> uv_;  // stable addresses muparser binds u and v to
  std::optional<JetProgram> program_;
};

// Evaluates a constant formula such as "7/24*pi" (ranges, constants). Throws std::invalid_argument.
double evaluateConstant(const std::string& text, const Constants& constants);

}  // namespace catlas
