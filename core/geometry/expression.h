#pragma once
// A scalar formula in the parameters u and v (and named constants), compiled once by muparser.
// Evaluation is cheap (bytecode) but not thread-safe: each thread works on its own copy of an Object.
#include <map>
#include <memory>
#include <string>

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
  const std::string& text() const { return text_; }

 private:
  void compile();
  std::string text_;
  Constants constants_;
  std::unique_ptr<mu::Parser> parser_;
  std::unique_ptr<double[]> uv_;  // stable addresses muparser binds u and v to
};

// Evaluates a constant formula such as "7/24*pi" (ranges, constants). Throws std::invalid_argument.
double evaluateConstant(const std::string& text, const Constants& constants);

}  // namespace catlas
