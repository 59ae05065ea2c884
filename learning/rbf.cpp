#include "learning/rbf.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace anticipate::learning {
namespace {

// Per-call scratch of `size` elements: on the stack up to N, else on the heap. Not
// initialised. Keeps Evaluate const and thread-safe without an allocation per call.
template <class T, std::size_t N>
class Scratch {
 public:
  explicit Scratch(std::size_t size) {
    if (size > N) {
      heap_.resize(size);
      data_ = heap_.data();
    }
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  T& operator[](std::size_t i) { return data_[i]; }
  T* data() { return data_; }

 private:
  T local_[N];
  std::vector<T> heap_;
  T* data_ = local_;
};

}  // namespace

RbfNetwork::RbfNetwork(const sim::Box& box, std::vector<int> dims, const RbfGridConfig& config)
    : dims_(std::move(dims)), config_(config) {
  if (config.centres < 2) throw std::invalid_argument("RbfNetwork: at least 2 centres per dimension");
  const int d = static_cast<int>(dims_.size());
  lo_.resize(d);
  spacing_.resize(d);
  count_.assign(d, config.centres);
  for (int i = 0; i < d; ++i) {
    const int k = dims_[i];
    if (!(box.hi[k] > box.lo[k])) throw std::invalid_argument("RbfNetwork: degenerate box");
    lo_[i] = box.lo[k];
    spacing_[i] = (box.hi[k] - box.lo[k]) / (config.centres - 1);
  }
  Finish();
}

RbfNetwork::RbfNetwork(std::vector<int> dims, std::vector<double> lo, std::vector<double> spacing,
                       std::vector<int> count, const RbfGridConfig& config)
    : dims_(std::move(dims)), config_(config), lo_(std::move(lo)), spacing_(std::move(spacing)), count_(std::move(count)) {
  const std::size_t d = dims_.size();
  if (lo_.size() != d || spacing_.size() != d || count_.size() != d)
    throw std::invalid_argument("RbfNetwork: one origin, spacing and count per dimension");
  for (std::size_t i = 0; i < d; ++i)
    if (count_[i] < 2 || count_[i] > kMaxCentres || !(spacing_[i] > 0) || !std::isfinite(lo_[i]))
      throw std::invalid_argument("RbfNetwork: 2.." + std::to_string(kMaxCentres) +
                                  " centres per dimension at a positive spacing");
  Finish();
}

void RbfNetwork::Finish() {
  const int d = static_cast<int>(dims_.size());
  sigma_.resize(d);
  stride_.resize(d);
  size_ = 1;
  row_ = 1;
  for (int i = d - 1; i >= 0; --i) {
    sigma_[i] = config_.width * spacing_[i];
    stride_[i] = size_;
    size_ *= count_[i];
    row_ = std::max(row_, count_[i]);
  }
}

Vector RbfNetwork::CentrePoint(int k, Vector base) const {
  for (std::size_t i = 0; i < dims_.size(); ++i) base[dims_[i]] = lo_[i] + ((k / stride_[i]) % count_[i]) * spacing_[i];
  return base;
}

bool RbfNetwork::SameGrid(const RbfNetwork& other) const {
  return dims_ == other.dims_ && lo_ == other.lo_ && spacing_ == other.spacing_ && count_ == other.count_;
}

double RbfNetwork::Evaluate(const Vector& w, const Vector& x, Vector* gradient, RbfFeatures* features) const {
  return EvaluateAt(w.data(), x, gradient, features, 0);
}

double RbfNetwork::EvaluateAt(const double* w, const Vector& x, Vector* gradient, RbfFeatures* features,
                              int offset) const {
  const int d = static_cast<int>(dims_.size());
  const int n = row_;
  // Per dimension: first active centre, count, their Gaussians (row i of g, n wide),
  // derivatives, and sums.
  const std::size_t grid = static_cast<std::size_t>(d) * n;
  Scratch<int, 3 * 16> ints(3 * static_cast<std::size_t>(d));
  Scratch<double, 3 * 16 + 2 * 256> doubles(3 * static_cast<std::size_t>(d) + 2 * grid);
  int* const first = ints.data();
  int* const count = first + d;
  int* const j = count + d;
  double* const sums = doubles.data();
  double* const dsums = sums + d;
  double* const dvalue = dsums + d;
  double* const g = dvalue + d;
  double* const dg = g + grid;
  double sum_all = 1.0;
  for (int i = 0; i < d; ++i) {
    const double xi = x[dims_[i]];
    const double reach = config_.cutoff * sigma_[i];
    int a = static_cast<int>(std::ceil((xi - reach - lo_[i]) / spacing_[i]));
    int b = static_cast<int>(std::floor((xi + reach - lo_[i]) / spacing_[i]));
    a = std::max(a, 0);
    b = std::min(b, count_[i] - 1);
    bool beyond = false;
    if (b < a) {  // far outside the grid: take the nearest centre so V stays defined
      a = b = std::clamp(static_cast<int>(std::lround((xi - lo_[i]) / spacing_[i])), 0, count_[i] - 1);
      beyond = true;
    }
    first[i] = a;
    count[i] = b - a + 1;
    double s = 0, ds = 0;
    const double inv_var = 1.0 / (sigma_[i] * sigma_[i]);
    for (int c = 0; c < count[i]; ++c) {
      const double r = xi - (lo_[i] + (a + c) * spacing_[i]);
      const double gauss = std::exp(-0.5 * r * r * inv_var);
      g[i * n + c] = gauss;
      dg[i * n + c] = -r * inv_var * gauss;
      s += gauss;
      ds += dg[i * n + c];
    }
    if (beyond && config_.normalised) {
      // Normalised, one centre is a factor of exactly 1 (V is flat out there); its tiny
      // Gaussian would instead underflow the product over dimensions to 0 (V = NaN).
      s = g[i * n + 0] = 1.0;
      ds = dg[i * n + 0] = 0.0;
    }
    if (s < 1e-300) {  // underflow far from the grid: use the nearest centre at full weight
      s = g[i * n + 0] = 1.0;
      ds = dg[i * n + 0] = 0.0;
      count[i] = 1;
    }
    sums[i] = s;
    dsums[i] = ds;
    sum_all *= s;
  }
  // Tensor product over the active centres. The last dimension runs innermost as a
  // tight loop: sum w g and sum w g' along it, then scale by the outer product.
  const double scale = config_.normalised ? 1.0 / sum_all : 1.0;
  const int last = d - 1;
  const int inner = count[last];
  const double* g_last = g + last * n;
  const double* dg_last = dg + last * n;
  std::size_t total = inner;
  for (int i = 0; i < last; ++i) total *= count[i];
  if (features) {
    features->index.resize(total);
    features->value.resize(total);
  }
  double value = 0;
  std::fill(dvalue, dvalue + d, 0.0);
  std::fill(j, j + d, 0);
  std::size_t written = 0;
  for (;;) {
    // Outer product over dimensions 0..last-1, and with one factor differentiated.
    int base = first[last] * stride_[last];
    double outer = 1.0;
    for (int i = 0; i < last; ++i) {
      base += (first[i] + j[i]) * stride_[i];
      outer *= g[i * n + j[i]];
    }
    const double* w_row = w + base;
    double s0 = 0, s1 = 0;
    for (int k = 0; k < inner; ++k) {
      s0 += w_row[k] * g_last[k];
      s1 += w_row[k] * dg_last[k];
    }
    value += outer * s0;
    if (gradient) {
      dvalue[last] += outer * s1;
      for (int i = 0; i < last; ++i) {
        double partial = dg[i * n + j[i]];
        for (int m = 0; m < last; ++m)
          if (m != i) partial *= g[m * n + j[m]];
        dvalue[i] += partial * s0;
      }
    }
    if (features) {
      const double f = outer * scale;
      for (int k = 0; k < inner; ++k) {
        features->index[written] = offset + base + k;
        features->value[written] = f * g_last[k];
        ++written;
      }
    }
    int i = last - 1;
    for (; i >= 0; --i) {
      if (++j[i] < count[i]) break;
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

RbfSum::RbfSum(std::vector<std::shared_ptr<const RbfNetwork>> grids) : grids_(std::move(grids)) {
  if (grids_.empty()) throw std::invalid_argument("RbfSum: at least one grid");
  for (const auto& g : grids_) size_ += g->Size();
}

double RbfSum::Evaluate(const Vector& w, const Vector& x, Vector* gradient, RbfFeatures* features) const {
  // The first grid writes the outputs; the others add theirs from per-thread scratch
  // (Evaluate runs on every TD step, from several threads at once).
  double value = grids_[0]->EvaluateAt(w.data(), x, gradient, features, 0);
  thread_local Vector part_gradient;
  thread_local RbfFeatures part;
  int offset = grids_[0]->Size();
  for (std::size_t k = 1; k < grids_.size(); ++k) {
    const RbfNetwork& g = *grids_[k];
    value += g.EvaluateAt(w.data() + offset, x, gradient ? &part_gradient : nullptr, features ? &part : nullptr, offset);
    if (gradient) *gradient += part_gradient;
    if (features) {
      features->index.insert(features->index.end(), part.index.begin(), part.index.end());
      features->value.insert(features->value.end(), part.value.begin(), part.value.end());
    }
    offset += g.Size();
  }
  return value;
}

}  // namespace anticipate::learning
