// libFuzzer target: the number expressions of scene files (sim/expression.h). An
// ExpressionError is the documented outcome; a non-finite result, any other
// exception, a crash or a sanitizer report is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>

#include "sim/expression.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::map<std::string, double> parameters = {{"m_a", 1.5}, {"m_b", 0.25}, {"L", 1e-300}, {"big", 1e300}};
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const double value = anticipate::sim::EvaluateExpression(text, parameters);
    if (!std::isfinite(value)) std::abort();
  } catch (const anticipate::sim::ExpressionError&) {
  }
  return 0;
}
