#pragma once
// A tiny arithmetic evaluator for numbers written in scene files: "pi/3",
// "1/(m_a + m_b)", "-0.5*pi". Grammar: + - * / ( ), unary minus, decimal numbers,
// the constant pi and named parameters. Nothing else: scene files are data.
#include <map>
#include <stdexcept>
#include <string>

namespace anticipate::sim {

class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Evaluates `text`; names other than `pi` are looked up in `parameters`.
// Throws ExpressionError (with the offending text) on a syntax error or unknown name.
double EvaluateExpression(const std::string& text,
                          const std::map<std::string, double>& parameters = {});

}  // namespace anticipate::sim
