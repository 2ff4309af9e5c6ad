#include "geometry/expression.h"

#include <muParser.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace catlas {
namespace {

void defineCommon(mu::Parser& p, const Constants& constants) {
  p.DefineConst("pi", std::numbers::pi);
  for (const auto& [name, value] : constants) p.DefineConst(name, value);
}

std::string describe(const mu::Parser::exception_type& e) {
  std::string msg = e.GetMsg();
  if (e.GetPos() >= 0 && !e.GetToken().empty() && msg.find(e.GetToken()) == std::string::npos)
    msg += " ('" + e.GetToken() + "')";
  return msg;
}

}  // namespace

Expression::Expression(const std::string& text, const Constants& constants)
    : text_(text), constants_(constants) {
  compile();
}

Expression::Expression(const Expression& other) : text_(other.text_), constants_(other.constants_) { compile(); }
// (compile() re-runs muparser so the copy owns its own bound variables; the program is rebuilt with it.)

Expression& Expression::operator=(const Expression& other) {
  if (this != &other) {
    text_ = other.text_;
    constants_ = other.constants_;
    compile();
  }
  return *this;
}

Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

void Expression::compile() {
  uv_ = std::make_unique<double[]>(2);
  uv_[0] = uv_[1] = 0.0;
  parser_ = std::make_unique<mu::Parser>();
  try {
    defineCommon(*parser_, constants_);
    parser_->DefineVar("u", &uv_[0]);
    parser_->DefineVar("v", &uv_[1]);
    parser_->SetExpr(text_);
    parser_->Eval();  // muparser compiles lazily: surface syntax and unknown-name errors now
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(describe(e));
  }
  compileProgram();
}

// The program must agree with muparser (precedence, function names) wherever muparser gives a value;
// any disagreement keeps muparser alone.
void Expression::compileProgram() {
  program_ = JetProgram::compile(text_, constants_);
  if (!program_) return;
  static const double kProbes[][2] = {{0.0, 0.0},  {0.37, 0.61}, {1.3, -0.7}, {-2.1, 2.9},
                                      {2.6, 0.2},  {-0.45, -1.9}, {5.5, 3.3}, {0.9, 1.0}};
  for (const auto& uv : kProbes) {
    uv_[0] = uv[0];
    uv_[1] = uv[1];
    double reference;
    try {
      reference = parser_->Eval();
    } catch (const mu::Parser::exception_type&) {
      continue;
    }
    const double mine = program_->value(uv[0], uv[1]);
    if (std::isnan(reference) && std::isnan(mine)) continue;
    if (!(std::abs(reference - mine) <= 1e-12 * std::max(1.0, std::abs(reference)))) {
      program_.reset();
      return;
    }
  }
}

double Expression::operator()(double u, double v) const {
  if (program_) return program_->value(u, v);
  uv_[0] = u;
  uv_[1] = v;
  return parser_->Eval();
}

double evaluateConstant(const std::string& text, const Constants& constants) {
  mu::Parser p;
  try {
    defineCommon(p, constants);
    p.SetExpr(text);
    double value = p.Eval();
    if (!std::isfinite(value)) throw std::invalid_argument("value is not finite");
    return value;
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(describe(e));
  }
}

}  // namespace catlas
