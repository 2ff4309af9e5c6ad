#pragma once
// A formula in u and v compiled to a small stack program that evaluates the value together with its
// exact first and second partial derivatives (forward-mode automatic differentiation, second order).
//
// Why: muparser has no derivatives, so every surface jet used to be a finite-difference stencil of
// 16 point evaluations of three formulas (30+ interpreter runs and as many sin/cos calls), which was
// most of analyse()'s time. One pass of this program costs about one evaluation and is exact.
//
// It covers the arithmetic subset the object files use (numbers, u, v, named constants, + - * / ^,
// unary signs, parentheses, the elementary functions of muparser). Anything else — muparser's
// comparison or ternary operators, variadic functions — makes compile() return no program, and the
// caller keeps muparser with finite differences, so no formula muparser accepts is ever refused.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace catlas {

// f and its partial derivatives at one (u, v). Plain aggregates without member initialisers, so the
// evaluation stacks are not zeroed on every call (brace-initialise: Jet2{} is all zeros).
struct Jet2 {
  double f, fu, fv, fuu, fuv, fvv;
};

// f and its first partial derivatives (Newton steps and normals need no more).
struct Jet1 {
  double f, fu, fv;
};

class JetProgram {
 public:
  // The program for text, or nullopt when text uses anything outside the supported subset.
  static std::optional<JetProgram> compile(const std::string& text, const std::map<std::string, double>& constants);

  double value(double u, double v) const;
  Jet2 jet(double u, double v) const;
  Jet1 jet1(double u, double v) const;

  enum class Op : unsigned char {
    Const, U, V, Add, Sub, Mul, Div, Neg, Pow, PowConst,
    Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Exp, Log, Log2, Log10, Sqrt, Abs
  };
  struct Instr {
    Op op;
    double c = 0;  // the number of Const, the exponent of PowConst
  };

 private:
  std::vector<Instr> code_;  // postfix
  int maxDepth_ = 0;
};

}  // namespace catlas
