#include "sim/expression.h"

#include <cctype>
#include <cmath>
#include <numbers>

namespace anticipate::sim {
namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::map<std::string, double>& parameters)
      : text_(text), parameters_(parameters) {}

  double Parse() {
    const double value = Sum();
    SkipSpace();
    if (pos_ != text_.size()) Fail("unexpected '" + text_.substr(pos_, 1) + "'");
    return value;
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    throw ExpressionError("cannot evaluate '" + text_ + "': " + why);
  }
  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool Accept(char c) {
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double Sum() {
    double value = Product();
    for (;;) {
      if (Accept('+')) value += Product();
      else if (Accept('-')) value -= Product();
      else return value;
    }
  }
  double Product() {
    double value = Unary();
    for (;;) {
      if (Accept('*')) {
        value *= Unary();
      } else if (Accept('/')) {
        const double divisor = Unary();
        if (divisor == 0.0) Fail("division by zero");
        value /= divisor;
      } else {
        return value;
      }
    }
  }
  double Unary() {
    if (Accept('-')) return -Unary();
    if (Accept('+')) return Unary();
    return Primary();
  }
  double Primary() {
    SkipSpace();
    if (Accept('(')) {
      const double value = Sum();
      if (!Accept(')')) Fail("missing ')'");
      return value;
    }
    if (pos_ >= text_.size()) Fail("unexpected end");
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(text_.substr(pos_), &used);
      } catch (const std::exception&) {
        Fail("bad number");
      }
      pos_ += used;
      return value;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        ++pos_;
      const std::string name = text_.substr(start, pos_ - start);
      if (name == "pi") return std::numbers::pi;
      const auto it = parameters_.find(name);
      if (it == parameters_.end()) Fail("unknown name '" + name + "'");
      return it->second;
    }
    Fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& text_;
  const std::map<std::string, double>& parameters_;
  std::size_t pos_ = 0;
};

}  // namespace

double EvaluateExpression(const std::string& text, const std::map<std::string, double>& parameters) {
  const double value = Parser(text, parameters).Parse();
  if (!std::isfinite(value)) throw ExpressionError("'" + text + "' is not a finite number");
  return value;
}

}  // namespace anticipate::sim
