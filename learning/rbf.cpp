#include "learning/rbf.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace anticipate::learning {

RbfNetwork::RbfNetwork(const sim::Box& box, std::vector<int> dims, const RbfGridConfig& config)
    : dims_(std::move(dims)), config_(config) {
  if (config.centres < 2) throw std::invalid_argument("RbfNetwork: at least 2 centres per dimension");
  const int d = static_cast<int>(dims_.size());
  lo_.resize(d);
  spacing_.resize(d);
  sigma_.resize(d);
  stride_.resize(d);
  first_.resize(d);
  sums_.resize(d);
  dsums_.resize(d);
  dvalue_.resize(d);
  j_.resize(d);
  count_.resize(d);
  g_.assign(d, std::vector<double>(config.centres));
  dg_.assign(d, std::vector<double>(config.centres));
  for (int i = d - 1; i >= 0; --i) {
    const int k = dims_[i];
    if (!(box.hi[k] > box.lo[k])) throw std::invalid_argument("RbfNetwork: degenerate box");
    lo_[i] = box.lo[k];
    spacing_[i] = (box.hi[k] - box.lo[k]) / (config.centres - 1);
    sigma_[i] = config.width * spacing_[i];
    stride_[i] = size_;
    size_ *= config.centres;
  }
}

double RbfNetwork::Evaluate(const Vector& w, const Vector& x, Vector* gradient, RbfFeatures* features) const {
  const int d = static_cast<int>(dims_.size());
  const int n = config_.centres;
  // Per dimension: active centres, their Gaussians, derivatives, and sums.
  double sum_all = 1.0;
  auto& sums = sums_;
  auto& dsums = dsums_;
  for (int i = 0; i < d; ++i) {
    const double xi = x[dims_[i]];
    const double reach = config_.cutoff * sigma_[i];
    int a = static_cast<int>(std::ceil((xi - reach - lo_[i]) / spacing_[i]));
    int b = static_cast<int>(std::floor((xi + reach - lo_[i]) / spacing_[i]));
    a = std::max(a, 0);
    b = std::min(b, n - 1);
    if (b < a) {  // far outside the grid: take the nearest centre so V stays defined
      a = b = std::clamp(static_cast<int>(std::lround((xi - lo_[i]) / spacing_[i])), 0, n - 1);
    }
    first_[i] = a;
    count_[i] = b - a + 1;
    double s = 0, ds = 0;
    const double inv_var = 1.0 / (sigma_[i] * sigma_[i]);
    for (int j = 0; j < count_[i]; ++j) {
      const double r = xi - (lo_[i] + (a + j) * spacing_[i]);
      const double g = std::exp(-0.5 * r * r * inv_var);
      g_[i][j] = g;
      dg_[i][j] = -r * inv_var * g;
      s += g;
      ds += dg_[i][j];
    }
    if (s < 1e-300) {  // underflow far from the grid: use the nearest centre at full weight
      s = g_[i][0] = 1.0;
      ds = dg_[i][0] = 0.0;
      count_[i] = 1;
    }
    sums[i] = s;
    dsums[i] = ds;
    sum_all *= s;
  }
  if (features) {
    features->index.clear();
    features->value.clear();
  }
  // Tensor product over the active centres: value and d/dx_i of sum w_k prod g.
  double value = 0;
  auto& dvalue = dvalue_;
  auto& j = j_;
  std::fill(dvalue.begin(), dvalue.end(), 0.0);
  std::fill(j.begin(), j.end(), 0);
  const double scale = config_.normalised ? 1.0 / sum_all : 1.0;
  for (;;) {
    int index = 0;
    double product = 1.0;
    for (int i = 0; i < d; ++i) {
      index += (first_[i] + j[i]) * stride_[i];
      product *= g_[i][j[i]];
    }
    const double wk = w[index];
    value += wk * product;
    if (gradient)
      for (int i = 0; i < d; ++i) {
        const double g = g_[i][j[i]];
        if (g > 0) dvalue[i] += wk * product / g * dg_[i][j[i]];
      }
    if (features) {
      features->index.push_back(index);
      features->value.push_back(product * scale);
    }
    int i = d - 1;
    for (; i >= 0; --i) {
      if (++j[i] < count_[i]) break;
      j[i] = 0;
    }
    if (i < 0) break;
  }
  if (gradient) {
    gradient->setZero(x.size());
    for (int i = 0; i < d; ++i) {
      // Normalised: V = N/S, dV/dx = (dN/dx - V dS/dx) / S, with dS/dx_i = S * ds_i / s_i.
      double grad = dvalue[i] * scale;
      if (config_.normalised) grad -= value * scale * dsums[i] / sums[i];
      (*gradient)[dims_[i]] = grad;
    }
  }
  return value * scale;
}

}  // namespace anticipate::learning
