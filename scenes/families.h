#pragma once
// Task families: registered generators of benchmark instances. A family draws
// instance k of a split from its own random stream, (family, split, k) -> SceneSpec,
// so train and test never share a draw and the same reference always gives the
// same scene. An instance is named wherever a scene goes as "NAME:K" (train),
// "NAME:SPLIT:K", and with family options "NAME(key=value,...):SPLIT:K".
// Whether an instance is feasible is decided from the model (scenes/feasibility.h),
// never from a run.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scenes/scene_spec.h"

namespace anticipate::scenes {

enum class Split { kTrain, kTest };
const char* ToString(Split split);
// "train" or "test"; throws std::invalid_argument naming the value otherwise.
Split ParseSplit(const std::string& text);

struct FamilyParameter {
  std::string name;
  std::string distribution;  // in words, with units: "uniform in [0.6, 1.1] m"
};

struct RouteClass {
  std::string name;         // "rotate_only"
  std::string description;  // what the instance asks and the SGA route that solves it
};

struct FamilyInstance {
  SceneSpec spec;
  std::string family;
  Split split = Split::kTrain;
  int index = 0;
  std::string route_class;  // the class it was drawn from (stratified by index)
  std::vector<std::pair<std::string, double>> drawn;  // the parameter values drawn
  std::string Ref() const;  // "NAME:SPLIT:K"
};

class Family {
 public:
  virtual ~Family() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual std::vector<FamilyParameter> parameters() const = 0;
  virtual std::vector<RouteClass> route_classes() const = 0;
  // Options a reference may set ("size" for the chain), with their defaults.
  virtual std::map<std::string, double> default_options() const { return {}; }
  // index >= 0. Throws std::invalid_argument for a bad index or option.
  virtual FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const = 0;
};

const std::vector<std::unique_ptr<Family>>& Families();
// Throws std::invalid_argument naming the family and the known ones.
const Family& FindFamily(const std::string& name);

struct FamilyRef {
  std::string family;
  std::map<std::string, double> options;
  Split split = Split::kTrain;
  int index = 0;
};
// True when `text` names a registered family before its first ':' or '('.
bool IsFamilyRef(const std::string& text);
// Parses "NAME[(k=v,...)][:SPLIT]:K"; throws std::invalid_argument naming the part that is wrong.
FamilyRef ParseFamilyRef(const std::string& text);
FamilyInstance Generate(const FamilyRef& ref);

// The random stream of one instance: a 64-bit seed mixed from (family, split, index).
std::uint64_t InstanceSeed(const std::string& family, Split split, int index);

}  // namespace anticipate::scenes
