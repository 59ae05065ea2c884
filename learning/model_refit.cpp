#include "learning/model_refit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "learning/linear_model.h"

namespace anticipate::learning {

InputResponseFit::InputResponseFit(const sim::Location& location, const Vector& limits, double scale,
                                   const WatchedRows& rows)
    : location_(location),
      limits_(limits),
      rows_(rows.a),
      held_(rows.held),
      threshold_(0.2 * scale * limits),
      pinv_b_(location.B.completeOrthogonalDecomposition().pseudoInverse()),
      gain_(Vector::Zero(location.B.cols())),
      vv_(Matrix::Zero(location.B.cols(), location.B.cols())) {
  y_.assign(rows_.size(), 0.0);
  vy_.assign(rows_.size(), Vector::Zero(location.B.cols()));
}

void InputResponseFit::Add(const Vector& x, const Vector& u, const Vector& next, double dt) {
  const Vector step = next - x;
  const Vector v = pinv_b_ * (step / dt - location_.A * x - location_.c);
  if (!v.allFinite() || !step.allFinite()) return;  // a diverged plant teaches nothing about its drive
  // A step no drive makes is not data: an angle wrapping round at +-pi (a jump across
  // half the invariant's box in one control step, in any coordinate, moved or held),
  // a reset. Rows add up accepted steps only, so a skipped jump leaves no offset.
  const Vector width = location_.invariant.hi - location_.invariant.lo;
  if ((step.cwiseAbs().array() > 0.5 * width.array()).any()) return;
  if ((v.cwiseAbs().array() > kMaxRealisedGain * limits_.array()).any()) return;
  for (int j = 0; j < v.size(); ++j)
    if (std::abs(u[j]) >= threshold_[j] && threshold_[j] > 0) gain_[j] = std::max(gain_[j], std::abs(v[j] / u[j]));
  vv_ += v * v.transpose();
  for (int k : held_) {
    const double y = y_[k] += rows_[k].dot(step);
    vy_[k] += v * y;
  }
  ++samples_;
}

InputResponse InputResponseFit::Result(const HeldRowMeter& meter) const {
  InputResponse r;
  r.gain = gain_;
  // How far each held row moved: the trial's one measurement (HeldRowMeter's rule).
  r.moved = meter.Moved();
  r.sensitivity.assign(rows_.size(), Vector());
  r.room.assign(rows_.size(), 0.0);
  // The room on the side the row moved toward (either side's nearer one if it did
  // not move): an entry off the slab's centre has more room one way than the other.
  const WatchedRows& rows = meter.rows();
  for (std::size_t k = 0; k < rows_.size() && meter.Started(); ++k) {
    const double start = meter.Start()[k], toward = meter.Toward()[k];
    const double up = rows.hi[k] - start, down = start - rows.lo[k];
    r.room[k] = std::max(0.0, toward > 0 ? up : toward < 0 ? down : std::min(up, down));
  }
  if (samples_ == 0) return r;
  // Least squares K = pinv(sum v v') sum v y: an input the trial never used gets no
  // sensitivity rather than an arbitrary one.
  Eigen::CompleteOrthogonalDecomposition<Matrix> solver(vv_);
  solver.setThreshold(1e-9);
  for (int k : held_) {
    if (vy_[k].norm() == 0) continue;
    const Vector sensitivity = solver.solve(vy_[k]);
    if (sensitivity.allFinite()) r.sensitivity[k] = sensitivity;
  }
  return r;
}

double RefitInputScale(const InputResponse& response, const Vector& limits, double scale) {
  double refit = scale;
  for (std::size_t k = 0; k < response.sensitivity.size(); ++k) {
    const Vector& sensitivity = response.sensitivity[k];
    if (sensitivity.size() != limits.size() || k >= response.room.size() || k >= response.moved.size()) continue;
    if (!(response.moved[k] > response.room[k])) continue;  // inside its room: not why the trial failed
    double predicted = 0;  // movement of a.x at full bound (scale 1)
    for (int j = 0; j < limits.size(); ++j) {
      // An input never commanded hard enough to measure its gain keeps the model's, 1.
      const double gain = j < response.gain.size() && response.gain[j] > 0 ? response.gain[j] : 1.0;
      predicted += std::abs(sensitivity[j]) * gain * limits[j];
    }
    if (!(predicted > 0) || !std::isfinite(predicted)) continue;
    refit = std::min(refit, 0.5 * response.room[k] / predicted);
  }
  return std::min(scale, std::max(refit, kMinInputScale));
}

}  // namespace anticipate::learning
