#pragma once
// The registered families (scenes/families.cpp lists them) and what they share.
#include <memory>
#include <random>

#include "scenes/families.h"

namespace anticipate::scenes {

std::unique_ptr<Family> MakeRelocate2dof();
std::unique_ptr<Family> MakeCarriage1dof();
std::unique_ptr<Family> MakeFriction1dof();
std::unique_ptr<Family> MakeDeadband2dof();
std::unique_ptr<Family> MakeTilted1dof();
std::unique_ptr<Family> MakePhysics2dof();
std::unique_ptr<Family> MakeTwoBalls2dof();
std::unique_ptr<Family> MakeChainFamily();
std::unique_ptr<Family> MakeArm3dof();

namespace family_detail {

// One instance's random stream.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double LogUniform(double lo, double hi);  // uniform in log: for masses and forces over decades

 private:
  std::mt19937_64 rng_;
};

// The spec of an embedded scene file (scenes/<name>.yaml at build time).
SceneSpec BaseSpec(const std::string& name);
// Index of a variable, body, joint or location by name; throws std::logic_error
// when the base scene lacks it (a build inconsistency, not a user error).
int VariableIndex(const SceneSpec& spec, const std::string& name);
int BodyIndex(const SceneSpec& spec, const std::string& name);
int JointIndex(const SceneSpec& spec, const std::string& name);
int LocationIndex(const SceneSpec& spec, const std::string& name);
// The final set as centre +- tolerance.
void SetFinal(SceneSpec& spec, const sim::Vector& centre, const sim::Vector& tolerance);
void CheckIndex(int index, const std::string& family);
// Moves the guard constraint on the single variable d (a = e_d) to be centred at
// `centre`, keeping its width; throws std::logic_error when there is none.
void Recentre(std::vector<sim::LinearConstraint>& constraints, int d, double centre);
// Fills an instance's identity: family, split, index, route class, and the spec's
// (and automaton's) name "<stem>_<split>_<index>".
void Identify(FamilyInstance& out, const std::string& family, Split split, int index, const std::string& route_class,
              const std::string& stem);

}  // namespace family_detail
}  // namespace anticipate::scenes
