#include "scenes/families.h"

#include <set>
#include <sstream>
#include <stdexcept>

#include "scenes/family_generators.h"
#include "sim/names.h"

namespace anticipate::scenes {

const char* ToString(Split split) { return split == Split::kTest ? "test" : "train"; }

Split ParseSplit(const std::string& text) {
  if (text == "train") return Split::kTrain;
  if (text == "test") return Split::kTest;
  throw std::invalid_argument("unknown split '" + text + "' (train, test)");
}

std::string FamilyInstance::Ref() const { return family + ":" + ToString(split) + ":" + std::to_string(index); }

const std::vector<std::unique_ptr<Family>>& Families() {
  static const std::vector<std::unique_ptr<Family>> families = [] {
    std::vector<std::unique_ptr<Family>> f;
    f.push_back(MakeRelocate2dof());
    f.push_back(MakeCarriage1dof());
    f.push_back(MakePhysics2dof());
    f.push_back(MakeTwoBalls2dof());
    f.push_back(MakeChainFamily());
    f.push_back(MakeArm3dof());
    f.push_back(MakeFriction1dof());
    f.push_back(MakeDeadband2dof());
    f.push_back(MakeTilted1dof());
    return f;
  }();
  return families;
}

const Family& FindFamily(const std::string& name) {
  std::string known;
  std::vector<std::string> names;
  for (const auto& f : Families()) {
    if (f->name() == name) return *f;
    known += (known.empty() ? "" : ", ") + f->name();
    names.push_back(f->name());
  }
  throw std::invalid_argument("unknown family '" + name + "'" + sim::DidYouMean(name, names) +
                              " (known: " + known + ")");
}

bool IsFamilyRef(const std::string& text) {
  const std::string name = text.substr(0, text.find_first_of(":("));
  if (name.size() == text.size()) return false;
  for (const auto& f : Families())
    if (f->name() == name) return true;
  return false;
}

namespace {
int ParseIndex(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || v < 0 || v > 1000000000)
    throw std::invalid_argument("family instance '" + whole + "': index '" + text + "' is not an integer in 0..1e9");
  return static_cast<int>(v);
}
}  // namespace

FamilyRef ParseFamilyRef(const std::string& text) {
  FamilyRef ref;
  std::string rest = text;
  const std::size_t cut = text.find_first_of(":(");
  ref.family = text.substr(0, cut);
  const Family& family = FindFamily(ref.family);
  ref.options = family.default_options();
  rest = cut == std::string::npos ? "" : text.substr(cut);
  if (!rest.empty() && rest[0] == '(') {
    const std::size_t close = rest.find(')');
    if (close == std::string::npos) throw std::invalid_argument("family instance '" + text + "': missing ')'");
    std::stringstream options(rest.substr(1, close - 1));
    std::set<std::string> given;  // a second value for a key would silently win
    for (std::string item; std::getline(options, item, ',');) {
      const std::size_t eq = item.find('=');
      const std::string key = item.substr(0, eq);
      if (eq == std::string::npos || !ref.options.count(key))
        throw std::invalid_argument("family instance '" + text + "': unknown option '" + item + "' of " + ref.family);
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(item.substr(eq + 1), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != item.size() - eq - 1)
        throw std::invalid_argument("family instance '" + text + "': option " + key + " = '" + item.substr(eq + 1) +
                                    "' is not a number");
      if (!given.insert(key).second)
        throw std::invalid_argument("family instance '" + text + "': option " + key + " is given twice");
      ref.options[key] = v;
    }
    rest = rest.substr(close + 1);
  }
  if (rest.empty() || rest[0] != ':')
    throw std::invalid_argument("family instance '" + text + "': expected NAME:K or NAME:SPLIT:K");
  rest = rest.substr(1);
  const std::size_t colon = rest.find(':');
  if (colon != std::string::npos) {
    ref.split = ParseSplit(rest.substr(0, colon));
    rest = rest.substr(colon + 1);
  }
  ref.index = ParseIndex(rest, text);
  return ref;
}

FamilyInstance Generate(const FamilyRef& ref) {
  return FindFamily(ref.family).Generate(ref.index, ref.split, ref.options);
}

std::uint64_t InstanceSeed(const std::string& family, Split split, int index) {
  // FNV-1a of the name, then SplitMix64 rounds over split and index: the streams of
  // train and test (and of different families) are unrelated.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : family) {
    h ^= c;
    h *= 1099511628211ull;
  }
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  h = mix(h ^ (split == Split::kTest ? 0x7465737400000000ull : 0x747261696e000000ull));
  return mix(h ^ static_cast<std::uint64_t>(index));
}

}  // namespace anticipate::scenes
