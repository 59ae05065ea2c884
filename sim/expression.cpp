#include "sim/expression.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace anticipate::sim {
namespace {

// Scene files are untrusted input: a bound on nesting keeps the recursive descent off
// the end of the stack, a bound on length keeps a check cheap.
constexpr int kMaxDepth = 100;
constexpr std::size_t kMaxLength = 4096;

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
  // Counts one level of nesting for the lifetime of a recursive call.
  struct Nest {
    explicit Nest(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxDepth) parser.Fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    ~Nest() { --parser.depth_; }
    Parser& parser;
  };
  double Unary() {
    if (Accept('-')) {
      const Nest nest(*this);
      return -Unary();
    }
    if (Accept('+')) {
      const Nest nest(*this);
      return Unary();
    }
    return Primary();
  }
  double Primary() {
    SkipSpace();
    if (Accept('(')) {
      const Nest nest(*this);
      const double value = Sum();
      if (!Accept(')')) Fail("missing ')'");
      return value;
    }
    if (pos_ >= text_.size()) Fail("unexpected end");
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      // Decimal only (the schema's numbers; no hex), parsed in place.
      double value = 0;
      const char* begin = text_.data() + pos_;
      const auto [end, error] = std::from_chars(begin, text_.data() + text_.size(), value);
      if (error == std::errc::invalid_argument) Fail("bad number");
      if (error == std::errc::result_out_of_range) {
        // Overflow is an error; underflow (a subnormal) reads as strtod's nearest double.
        const std::string digits(begin, end);
        value = std::strtod(digits.c_str(), nullptr);
        if (!std::isfinite(value) || std::abs(value) >= 1.0) Fail("number out of range");
      }
      pos_ += static_cast<std::size_t>(end - begin);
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
  int depth_ = 0;
};

}  // namespace

double EvaluateExpression(const std::string& text, const std::map<std::string, double>& parameters) {
  if (text.size() > kMaxLength)
    throw ExpressionError("an expression of " + std::to_string(text.size()) + " characters is longer than the " +
                          std::to_string(kMaxLength) + " allowed");
  const double value = Parser(text, parameters).Parse();
  if (!std::isfinite(value)) throw ExpressionError("'" + text + "' is not a finite number");
  return value;
}

}  // namespace anticipate::sim
