#include "learning/location_models.h"

#include <algorithm>
#include <cmath>

#include "learning/linear_model.h"

namespace anticipate::learning {

WatchedRows WatchRows(const sim::Location& location, const Vector& target, const Vector& tolerance) {
  WatchedRows w;
  for (const auto& c : location.invariant_constraints) {
    w.a.push_back(c.a);
    w.lo.push_back(c.lo);
    w.hi.push_back(c.hi);
  }
  w.constraints = w.a.size();
  const int n = static_cast<int>(location.A.rows());
  if (target.size() == n && tolerance.size() == n)
    for (int d = 0; d < n; ++d) {
      w.a.push_back(Vector::Unit(n, d));
      w.lo.push_back(target[d] - tolerance[d]);
      w.hi.push_back(target[d] + tolerance[d]);
    }
  w.jump = 0.5 * (location.invariant.hi - location.invariant.lo);
  const Matrix basis = ReachableBasis(location);
  for (std::size_t k = 0; k < w.a.size(); ++k)
    if (HeldConstant(basis, w.a[k])) w.held.push_back(static_cast<int>(k));
  return w;
}

HeldRowMeter::HeldRowMeter(WatchedRows rows)
    : rows_(std::move(rows)),
      start_(rows_.a.size(), 0.0),
      moved_(rows_.a.size(), 0.0),
      toward_(rows_.a.size(), 0.0),
      jumped_(rows_.a.size(), 0.0) {}

void HeldRowMeter::See(const Vector& x) {
  if (!started_) {
    for (int k : rows_.held) start_[k] = rows_.a[k].dot(x);
    started_ = true;
  } else if (rows_.jump.size() == x.size() && ((x - last_).cwiseAbs().array() > rows_.jump.array()).any()) {
    const Vector step = x - last_;
    for (int k : rows_.held) jumped_[k] += rows_.a[k].dot(step);
  }
  last_ = x;
  for (int k : rows_.held) {
    const double y = rows_.a[k].dot(x) - start_[k] - jumped_[k];
    if (std::abs(y) > moved_[k]) {  // false for NaN: a diverged state measures nothing
      moved_[k] = std::abs(y);
      toward_[k] = y;
    }
  }
}

std::vector<double> HeldRowMeter::ConstraintDrift() const {
  return std::vector<double>(moved_.begin(), moved_.begin() + static_cast<long>(rows_.constraints));
}

LocationModels::LocationModels(const sim::HybridAutomaton& automaton)
    : automaton_(automaton), input_scale_(automaton.locations.size(), 1.0), held_drift_(automaton.locations.size()) {}

void LocationModels::CutInputScale(int location, double scale) {
  input_scale_[location] = std::min(input_scale_[location], scale);
}

bool LocationModels::ObserveDrift(int location, const std::vector<double>& drift) {
  auto& here = held_drift_[location];
  if (here.size() < drift.size()) here.resize(drift.size(), 0.0);
  bool grew = false;
  for (std::size_t k = 0; k < drift.size(); ++k)
    if (drift[k] > here[k]) {
      here[k] = drift[k];
      grew = true;
    }
  if (grew) ++drift_version_;
  return grew;
}

}  // namespace anticipate::learning
