#include "geometry/jet_program.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

namespace catlas {
namespace {

using Op = JetProgram::Op;
using Instr = JetProgram::Instr;
using Code = std::vector<Instr>;

// Deeper programs than this fall back to muparser (the evaluation stacks live on the C++ stack).
constexpr int kMaxDepth = 48;

// Recursive descent over muparser's precedence for the subset: + - lowest, then * / and the unary
// signs, then ^ (right-associative). Any token outside the subset sets failed.
class Parser {
 public:
  Parser(const std::string& text, const std::map<std::string, double>& constants) : s_(text), constants_(constants) {}

  bool parse(Code& out) {
    out = expr();
    skipSpace();
    return !failed_ && pos_ == s_.size();
  }

 private:
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == c) return ++pos_, true;
    return false;
  }
  static void append(Code& a, const Code& b) { a.insert(a.end(), b.begin(), b.end()); }

  Code expr() {
    Code c = term();
    while (!failed_) {
      if (accept('+')) append(c, term()), c.push_back({Op::Add});
      else if (accept('-')) append(c, term()), c.push_back({Op::Sub});
      else break;
    }
    return c;
  }
  Code term() {
    Code c = unary();
    while (!failed_) {
      if (accept('*')) append(c, unary()), c.push_back({Op::Mul});
      else if (accept('/')) append(c, unary()), c.push_back({Op::Div});
      else break;
    }
    return c;
  }
  Code unary() {
    if (accept('-')) {
      Code c = unary();
      c.push_back({Op::Neg});
      return c;
    }
    if (accept('+')) return unary();
    return power();
  }
  Code power() {
    Code base = primary();
    if (failed_ || !accept('^')) return base;
    Code exponent = unary();  // right-associative, and 2^-1 is allowed as in muparser
    bool constant = true;
    for (const Instr& i : exponent) constant &= (i.op != Op::U && i.op != Op::V);
    if (constant) {
      JetProgram::Instr p{Op::PowConst, evaluateConstant(exponent)};
      base.push_back(p);
    } else {
      append(base, exponent);
      base.push_back({Op::Pow});
    }
    return base;
  }
  Code primary() {
    skipSpace();
    if (pos_ >= s_.size()) return fail();
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      Code inner = expr();
      if (!accept(')')) return fail();
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    return fail();
  }
  Code number() {
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double x = std::strtod(begin, &end);
    if (end == begin) return fail();
    pos_ += size_t(end - begin);
    return {{Op::Const, x}};
  }
  Code name() {
    const size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    const std::string id = s_.substr(start, pos_ - start);
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == '(') return call(id);
    if (id == "u") return {{Op::U}};
    if (id == "v") return {{Op::V}};
    if (auto it = constants_.find(id); it != constants_.end()) return {{Op::Const, it->second}};
    if (id == "pi" || id == "_pi") return {{Op::Const, std::numbers::pi}};
    if (id == "_e") return {{Op::Const, std::numbers::e}};
    return fail();
  }
  Code call(const std::string& id) {
    static const std::map<std::string, Op> kFunctions = {
        {"sin", Op::Sin},   {"cos", Op::Cos},   {"tan", Op::Tan},     {"asin", Op::Asin}, {"acos", Op::Acos},
        {"atan", Op::Atan}, {"sinh", Op::Sinh}, {"cosh", Op::Cosh},   {"tanh", Op::Tanh}, {"exp", Op::Exp},
        {"log", Op::Log},   {"ln", Op::Log},    {"log2", Op::Log2},   {"log10", Op::Log10}, {"sqrt", Op::Sqrt},
        {"abs", Op::Abs}};
    const auto it = kFunctions.find(id);
    if (it == kFunctions.end() || !accept('(')) return fail();
    Code arg = expr();
    if (!accept(')')) return fail();
    arg.push_back({it->second});
    return arg;
  }
  Code fail() {
    failed_ = true;
    return {};
  }
  double evaluateConstant(const Code& code);

  const std::string& s_;
  const std::map<std::string, double>& constants_;
  size_t pos_ = 0;
  bool failed_ = false;
};

int stackDepth(const Code& code) {
  int depth = 0, most = 0;
  for (const Instr& i : code) {
    switch (i.op) {
      case Op::Const: case Op::U: case Op::V: ++depth; break;
      case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Pow: --depth; break;
      default: break;  // unary: depth unchanged
    }
    if (depth < 1) return -1;
    most = std::max(most, depth);
  }
  return depth == 1 ? most : -1;
}

// g(x), g'(x), g''(x) of the unary functions.
struct Derivs {
  double g0, g1, g2;
};

// sin and cos of the same argument recur across a patch's three formulas (x = r cos u sin v,
// y = r sin u sin v, ...): a tiny per-thread cache turns five libm calls into two sincos.
struct SinCos {
  double s, c;
};
SinCos sinCos(double x) {
  thread_local double keys[4] = {NAN, NAN, NAN, NAN};
  thread_local SinCos values[4];
  thread_local int next = 0;
  for (int k = 0; k < 4; ++k)
    if (keys[k] == x) return values[k];
  SinCos r{std::sin(x), std::cos(x)};
  keys[next] = x, values[next] = r;
  next = (next + 1) & 3;
  return r;
}

// x^e by multiplication when e is a small non-negative integer (v^2 is most of the paper's formulas, and
// std::pow was a tenth of a whole generation's time); std::pow otherwise.
double powSmall(double x, double e) {
  if (e == 2) return x * x;
  if (e == 1) return x;
  if (e == 0) return 1;
  if (e == 3) return x * x * x;
  if (e == 4) { const double x2 = x * x; return x2 * x2; }
  return std::pow(x, e);
}

double powTerm(double coefficient, double x, double e) { return coefficient == 0 ? 0.0 : coefficient * powSmall(x, e); }

// Order says how many of g, g', g'' the caller uses: the value-only and first-order evaluators skip the
// rest (libm calls set errno, so the compiler cannot drop an unused pow or sinh by itself).
template <int Order>
Derivs unaryDerivsUpTo(Op op, double x, double c) {
  constexpr bool d1 = Order >= 1, d2 = Order >= 2;
  switch (op) {
    case Op::Neg: return {-x, -1, 0};
    case Op::Sin: { const SinCos t = sinCos(x); return {t.s, t.c, -t.s}; }
    case Op::Cos: { const SinCos t = sinCos(x); return {t.c, -t.s, -t.c}; }
    case Op::Tan: { const double t = std::tan(x), d = 1 + t * t; return {t, d, 2 * t * d}; }
    case Op::Asin: { const double w = 1 - x * x; return {std::asin(x), d1 ? 1 / std::sqrt(w) : 0, d2 ? x / (w * std::sqrt(w)) : 0}; }
    case Op::Acos: { const double w = 1 - x * x; return {std::acos(x), d1 ? -1 / std::sqrt(w) : 0, d2 ? -x / (w * std::sqrt(w)) : 0}; }
    case Op::Atan: { const double w = 1 + x * x; return {std::atan(x), 1 / w, -2 * x / (w * w)}; }
    case Op::Sinh: { const double s = std::sinh(x); return {s, d1 ? std::cosh(x) : 0, s}; }
    case Op::Cosh: { const double ch = std::cosh(x); return {ch, d1 ? std::sinh(x) : 0, ch}; }
    case Op::Tanh: { const double t = std::tanh(x), d = 1 - t * t; return {t, d, -2 * t * d}; }
    case Op::Exp: { const double e = std::exp(x); return {e, e, e}; }
    case Op::Log: return {std::log(x), 1 / x, -1 / (x * x)};
    case Op::Log2: return {std::log2(x), 1 / (x * std::numbers::ln2), -1 / (x * x * std::numbers::ln2)};
    case Op::Log10: return {std::log10(x), 1 / (x * std::numbers::ln10), -1 / (x * x * std::numbers::ln10)};
    case Op::Sqrt: { const double s = std::sqrt(x); return {s, 0.5 / s, -0.25 / (s * x)}; }
    case Op::Abs: return {std::abs(x), x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0), 0};
    case Op::PowConst:
      return {powSmall(x, c), d1 ? powTerm(c, x, c - 1) : 0, d2 ? powTerm(c * (c - 1), x, c - 2) : 0};
    default: return {x, 1, 0};
  }
}

Derivs unaryDerivs(Op op, double x, double c) { return unaryDerivsUpTo<2>(op, x, c); }

Jet2 chain(const Jet2& a, const Derivs& d) {
  return {d.g0,
          d.g1 * a.fu,
          d.g1 * a.fv,
          d.g2 * a.fu * a.fu + d.g1 * a.fuu,
          d.g2 * a.fu * a.fv + d.g1 * a.fuv,
          d.g2 * a.fv * a.fv + d.g1 * a.fvv};
}

Jet2 product(const Jet2& a, const Jet2& b) {
  return {a.f * b.f,
          a.fu * b.f + a.f * b.fu,
          a.fv * b.f + a.f * b.fv,
          a.fuu * b.f + 2 * a.fu * b.fu + a.f * b.fuu,
          a.fuv * b.f + a.fu * b.fv + a.fv * b.fu + a.f * b.fuv,
          a.fvv * b.f + 2 * a.fv * b.fv + a.f * b.fvv};
}

Jet2 sum(const Jet2& a, const Jet2& b, double sign) {
  return {a.f + sign * b.f, a.fu + sign * b.fu, a.fv + sign * b.fv,
          a.fuu + sign * b.fuu, a.fuv + sign * b.fuv, a.fvv + sign * b.fvv};
}

Jet2 reciprocal(const Jet2& b) {
  const double g = 1 / b.f;
  return chain(b, {g, -g * g, 2 * g * g * g});
}

// a^b with a jet exponent. For a > 0 it is exp(b log a). Elsewhere the value is std::pow's, as muparser
// gives it ((-2)^2 = 4, 0^0 = 1: a formula like v^v must not turn into NaN at v = 0, where muparser
// checked it); if b is locally constant the derivatives are those of x^c, and with a varying exponent
// a^b has no real derivatives at a <= 0 (NaN, as the real analysis says). Found by fuzz_formula.
Jet2 power(const Jet2& a, const Jet2& b) {
  if (a.f > 0) {
    const Jet2 e = product(b, chain(a, unaryDerivs(Op::Log, a.f, 0)));
    Jet2 r = chain(e, unaryDerivs(Op::Exp, e.f, 0));
    r.f = std::pow(a.f, b.f);  // the exact value, not exp(log) rounded twice
    return r;
  }
  if (b.fu == 0 && b.fv == 0 && b.fuu == 0 && b.fuv == 0 && b.fvv == 0) return chain(a, unaryDerivs(Op::PowConst, a.f, b.f));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {std::pow(a.f, b.f), nan, nan, nan, nan, nan};
}

double binaryValue(Op op, double a, double b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    default: return std::pow(a, b);
  }
}

bool isBinary(Op op) { return op == Op::Add || op == Op::Sub || op == Op::Mul || op == Op::Div || op == Op::Pow; }

double runValue(const Code& code, double u, double v) {
  std::array<double, kMaxDepth + 1> st;
  int top = -1;
  for (const Instr& i : code) {
    switch (i.op) {
      case Op::Const: st[++top] = i.c; break;
      case Op::U: st[++top] = u; break;
      case Op::V: st[++top] = v; break;
      default:
        if (isBinary(i.op)) {
          st[top - 1] = binaryValue(i.op, st[top - 1], st[top]);
          --top;
        } else {
          st[top] = unaryDerivsUpTo<0>(i.op, st[top], i.c).g0;
        }
    }
  }
  return st[0];
}

double Parser::evaluateConstant(const Code& code) {
  if (stackDepth(code) < 0) return failed_ = true, 0.0;
  return runValue(code, 0, 0);
}

Jet1 chain1(const Jet1& a, const Derivs& d) { return {d.g0, d.g1 * a.fu, d.g1 * a.fv}; }
Jet1 product1(const Jet1& a, const Jet1& b) { return {a.f * b.f, a.fu * b.f + a.f * b.fu, a.fv * b.f + a.f * b.fv}; }
Jet1 sum1(const Jet1& a, const Jet1& b, double sign) { return {a.f + sign * b.f, a.fu + sign * b.fu, a.fv + sign * b.fv}; }
// As power() above, to first order.
Jet1 power1(const Jet1& a, const Jet1& b) {
  if (a.f > 0) {
    const Jet1 e = product1(b, chain1(a, unaryDerivs(Op::Log, a.f, 0)));
    Jet1 r = chain1(e, unaryDerivs(Op::Exp, e.f, 0));
    r.f = std::pow(a.f, b.f);
    return r;
  }
  if (b.fu == 0 && b.fv == 0) return chain1(a, unaryDerivsUpTo<1>(Op::PowConst, a.f, b.f));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {std::pow(a.f, b.f), nan, nan};
}

}  // namespace

std::optional<JetProgram> JetProgram::compile(const std::string& text, const std::map<std::string, double>& constants) {
  JetProgram p;
  Parser parser(text, constants);
  if (!parser.parse(p.code_)) return std::nullopt;
  p.maxDepth_ = stackDepth(p.code_);
  if (p.maxDepth_ < 1 || p.maxDepth_ > kMaxDepth) return std::nullopt;
  return p;
}

double JetProgram::value(double u, double v) const { return runValue(code_, u, v); }

Jet2 JetProgram::jet(double u, double v) const {
  std::array<Jet2, kMaxDepth + 1> st;
  int top = -1;
  for (const Instr& i : code_) {
    switch (i.op) {
      case Op::Const: st[++top] = {i.c, 0, 0, 0, 0, 0}; break;
      case Op::U: st[++top] = {u, 1, 0, 0, 0, 0}; break;
      case Op::V: st[++top] = {v, 0, 1, 0, 0, 0}; break;
      case Op::Add: st[top - 1] = sum(st[top - 1], st[top], 1), --top; break;
      case Op::Sub: st[top - 1] = sum(st[top - 1], st[top], -1), --top; break;
      case Op::Mul: st[top - 1] = product(st[top - 1], st[top]), --top; break;
      case Op::Div: st[top - 1] = product(st[top - 1], reciprocal(st[top])), --top; break;
      case Op::Pow: st[top - 1] = power(st[top - 1], st[top]), --top; break;
      default: st[top] = chain(st[top], unaryDerivs(i.op, st[top].f, i.c));
    }
  }
  return st[0];
}

// The same program on first-order jets.
Jet1 JetProgram::jet1(double u, double v) const {
  std::array<Jet1, kMaxDepth + 1> st;
  int top = -1;
  for (const Instr& i : code_) {
    switch (i.op) {
      case Op::Const: st[++top] = {i.c, 0, 0}; break;
      case Op::U: st[++top] = {u, 1, 0}; break;
      case Op::V: st[++top] = {v, 0, 1}; break;
      case Op::Add: st[top - 1] = sum1(st[top - 1], st[top], 1), --top; break;
      case Op::Sub: st[top - 1] = sum1(st[top - 1], st[top], -1), --top; break;
      case Op::Mul: st[top - 1] = product1(st[top - 1], st[top]), --top; break;
      case Op::Div: {
        const double g = 1 / st[top].f;
        st[top - 1] = product1(st[top - 1], chain1(st[top], {g, -g * g, 0})), --top;
        break;
      }
      case Op::Pow: st[top - 1] = power1(st[top - 1], st[top]), --top; break;
      default: st[top] = chain1(st[top], unaryDerivsUpTo<1>(i.op, st[top].f, i.c));
    }
  }
  return st[0];
}

}  // namespace catlas
