#include "sim/observables.h"

#include <cmath>
#include <stdexcept>

namespace anticipate::sim {
namespace {

using K = ObservableSpec::Kind;

// Radius and azimuth are polar coordinates in the world's xy plane about the origin;
// writing one keeps the other.
void WriteRadius(double r, Vector3& p) {
  const double az = std::atan2(p.y(), p.x());
  p.x() = r * std::cos(az);
  p.y() = r * std::sin(az);
}
void WriteAzimuth(double az, Vector3& p) {
  const double r = std::hypot(p.x(), p.y());
  p.x() = r * std::cos(az);
  p.y() = r * std::sin(az);
}

constexpr ObservableKindInfo kKinds[] = {
    {K::kJointPosition, "position", true, [](double v, double& q, double&) { q = v; }, nullptr,
     [](const WorldProbe& w, int j) { return w.JointPosition(j); }},
    {K::kJointVelocity, "velocity", true, [](double v, double&, double& qd) { qd = v; }, nullptr,
     [](const WorldProbe& w, int j) { return w.JointVelocity(j); }},
    {K::kBodyRadius, "radius", false, nullptr, WriteRadius,
     [](const WorldProbe& w, int b) {
       const Vector3 p = w.BodyPosition(b);
       return std::hypot(p.x(), p.y());
     }},
    {K::kBodyAzimuth, "azimuth", false, nullptr, WriteAzimuth,
     [](const WorldProbe& w, int b) {
       const Vector3 p = w.BodyPosition(b);
       return std::atan2(p.y(), p.x());
     }},
    {K::kBodyX, "x", false, nullptr, [](double v, Vector3& p) { p.x() = v; },
     [](const WorldProbe& w, int b) { return w.BodyPosition(b).x(); }},
    {K::kBodyY, "y", false, nullptr, [](double v, Vector3& p) { p.y() = v; },
     [](const WorldProbe& w, int b) { return w.BodyPosition(b).y(); }},
    {K::kBodyZ, "z", false, nullptr, [](double v, Vector3& p) { p.z() = v; },
     [](const WorldProbe& w, int b) { return w.BodyPosition(b).z(); }},
};

}  // namespace

std::span<const ObservableKindInfo> ObservableKinds() { return kKinds; }

const ObservableKindInfo& KindInfo(ObservableSpec::Kind kind) {
  const auto i = static_cast<std::size_t>(kind);
  if (i >= std::size(kKinds) || kKinds[i].kind != kind) throw std::logic_error("ObservableKinds: kind out of order");
  return kKinds[i];
}

Eigen::VectorXd ReadObservables(const std::vector<ObservableSpec>& observables, const WorldProbe& world) {
  Eigen::VectorXd x(observables.size());
  for (std::size_t d = 0; d < observables.size(); ++d)
    x[d] = KindInfo(observables[d].kind).read(world, observables[d].index);
  return x;
}

}  // namespace anticipate::sim
