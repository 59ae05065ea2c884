#pragma once
// The observable kinds as one table: for each kind, how a state variable is written
// into a world (before and while bodies are placed) and read back off it. The
// kinematic tree writes with it; every backend reads with it through a WorldProbe
// over its own bodies, so a new kind is one row here and nothing else.
#include <span>

#include "sim/world.h"

namespace anticipate::sim {

// What an observable is read from: each backend implements it over its own world.
class WorldProbe {
 public:
  virtual double JointPosition(int joint) const = 0;  // rad (revolute) or m (prismatic)
  virtual double JointVelocity(int joint) const = 0;  // rad/s or m/s
  virtual Vector3 BodyPosition(int body) const = 0;   // m, world frame

 protected:
  ~WorldProbe() = default;
};

struct ObservableKindInfo {
  ObservableSpec::Kind kind;
  const char* quantity;  // as scene files name it: "position", "velocity", "radius", ...
  bool of_joint;         // the index names a joint (else a body)
  // Joint kinds: sets the joint's coordinate q (rad or m) or rate qd from `value`,
  // before the bodies are placed. Null for body kinds.
  void (*write_joint)(double value, double& q, double& qd);
  // Body kinds: moves the body's world position (m) so that it reads `value`, after
  // the bodies are placed. Null for joint kinds.
  void (*write_body)(double value, Vector3& position);
  // The value (state units) of the observable with this index.
  double (*read)(const WorldProbe& world, int index);
};

// Every kind, one row each, in enum order.
std::span<const ObservableKindInfo> ObservableKinds();
const ObservableKindInfo& KindInfo(ObservableSpec::Kind kind);

// The state x read off `world` through the observables, one per state variable.
Eigen::VectorXd ReadObservables(const std::vector<ObservableSpec>& observables, const WorldProbe& world);

}  // namespace anticipate::sim
