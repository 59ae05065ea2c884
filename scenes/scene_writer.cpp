// WriteSceneYaml: a spec back to a scene file that reads back to the same spec.
#include <cctype>
#include <charconv>
#include <cmath>
#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "scenes/scene_loader.h"

namespace anticipate::scenes {
namespace {

// The shortest text that reads back to the same double; -0 is written as 0.
std::string Num(double v) {
  if (v == 0) return "0";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// Plain when the text is a plain identifier YAML reads as a string, quoted otherwise.
std::string Quote(const std::string& s) {
  bool plain = !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_');
  for (char c : s) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '.');
  for (const char* word : {"true", "false", "null", "yes", "no", "on", "off", "y", "n", "nan", "inf", "pi"}) {
    std::string lower = s;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    plain = plain && lower != word;
  }
  if (plain) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += std::string("\\") + c;
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else out += c;
  }
  return out + "\"";
}

std::string Vec3(const sim::Vector3& v) { return std::string("[") + Num(v[0]) + ", " + Num(v[1]) + ", " + Num(v[2]) + "]"; }

std::string List(const sim::Vector& v) {
  std::string out = "[";
  for (int i = 0; i < v.size(); ++i) out += (i ? ", " : "") + Num(v[i]);
  return out + "]";
}

class Writer {
 public:
  explicit Writer(const SceneSpec& spec) : spec_(spec), ha_(spec.automaton) {}

  std::string Write() {
    out_ << "name: " << Quote(spec_.name) << "\n";
    if (!spec_.description.empty()) out_ << "description: " << Quote(spec_.description) << "\n";
    out_ << "variables:\n";
    for (const auto& v : ha_.variables) {
      out_ << "  - {name: " << Quote(v.name);
      if (!v.unit.empty()) out_ << ", unit: " << Quote(v.unit);
      if (v.reach_tolerance != 0) out_ << ", reach_tolerance: " << Num(v.reach_tolerance);
      out_ << "}\n";
    }
    out_ << "inputs:\n";
    for (const auto& u : ha_.inputs) {
      out_ << "  - {name: " << Quote(u.name);
      if (!u.unit.empty()) out_ << ", unit: " << Quote(u.unit);
      out_ << ", max: " << Num(u.max) << "}\n";
    }
    out_ << "locations:\n";
    for (const auto& z : ha_.locations) Location(z);
    if (!ha_.transitions.empty()) {
      out_ << "transitions:\n";
      for (const auto& t : ha_.transitions) Transition(t);
    }
    const sim::Task& task = ha_.task;
    out_ << "task:\n"
         << "  initial: {location: " << Quote(LocationName(task.initial_location))
         << ", state: " << List(task.initial_state) << "}\n"
         << "  final: {location: " << Quote(LocationName(task.final_location)) << ", box: " << Box(task.final_set)
         << "}\n";
    Learning();
    if (spec_.world.present) World();
    return out_.str();
  }

 private:
  const std::string& Var(int i) const { return ha_.variables.at(i).name; }
  std::string LocationName(int i) const { return ha_.locations.at(i).name; }

  std::string Box(const sim::Box& box) const {
    std::string out = "{";
    for (int d = 0; d < box.lo.size(); ++d)
      out += (d ? ", " : "") + Quote(Var(d)) + ": [" + Num(box.lo[d]) + ", " + Num(box.hi[d]) + "]";
    return out + "}";
  }

  // {name: coef, ..., const: c} for the non-zero terms of one row.
  std::string Row(const sim::Matrix& A, const sim::Matrix* B, const sim::Vector& c, int row) const {
    std::string out;
    auto add = [&](const std::string& name, double coef) { out += std::string(out.empty() ? "" : ", ") + Quote(name) + ": " + Num(coef); };
    for (int j = 0; j < A.cols(); ++j)
      if (A(row, j) != 0) add(Var(j), A(row, j));
    if (B)
      for (int k = 0; k < B->cols(); ++k)
        if ((*B)(row, k) != 0) add(ha_.inputs.at(k).name, (*B)(row, k));
    if (c[row] != 0 || out.empty()) out += std::string(out.empty() ? "" : ", ") + "const: " + Num(c[row]);
    return std::string("{") + out + "}";
  }

  std::string Constraint(const sim::LinearConstraint& c) const {
    std::string terms;
    for (int j = 0; j < c.a.size(); ++j)
      if (c.a[j] != 0) terms += std::string(terms.empty() ? "" : ", ") + Quote(Var(j)) + ": " + Num(c.a[j]);
    std::string out = std::string("{terms: {") + terms + "}";
    if (std::isfinite(c.lo)) out += ", lo: " + Num(c.lo);
    if (std::isfinite(c.hi)) out += ", hi: " + Num(c.hi);
    return out + "}";
  }

  void Location(const sim::Location& z) {
    out_ << "  - name: " << Quote(z.name) << "\n    flow: {";
    bool first = true;
    for (int r = 0; r < z.A.rows(); ++r) {
      const bool zero = z.A.row(r).isZero(0) && z.B.row(r).isZero(0) && z.c[r] == 0;
      if (zero) continue;
      out_ << (first ? "" : ", ") << Quote(Var(r)) << ": " << Row(z.A, &z.B, z.c, r);
      first = false;
    }
    out_ << "}\n    invariant: " << Box(z.invariant) << "\n";
    if (!z.invariant_constraints.empty()) {
      out_ << "    constraints:\n";
      for (const auto& c : z.invariant_constraints) out_ << "      - " << Constraint(c) << "\n";
    }
  }

  void Transition(const sim::Transition& t) {
    out_ << "  - from: " << Quote(LocationName(t.from)) << "\n    to: " << Quote(LocationName(t.to)) << "\n";
    if (!t.guard_constraints.empty()) {
      out_ << "    guard:\n";
      for (const auto& c : t.guard_constraints) out_ << "      - " << Constraint(c) << "\n";
    }
    std::string assign;
    const long n = t.reset.map.rows();
    for (int r = 0; r < n; ++r) {
      const bool identity = t.reset.offset[r] == 0 && t.reset.map.row(r) == sim::Matrix::Identity(n, n).row(r);
      if (identity) continue;
      assign += std::string(assign.empty() ? "" : ", ") + Quote(Var(r)) + ": " + Row(t.reset.map, nullptr, t.reset.offset, r);
    }
    std::string actions;
    for (const auto& a : t.reset.actions)
      actions += std::string(actions.empty() ? "" : ", ") + std::string("{") + sim::ToString(a.verb) + ": " + Quote(a.object) + "}";
    if (assign.empty() && actions.empty()) return;
    out_ << "    reset: {";
    if (!assign.empty()) out_ << "assign: {" << assign << "}";
    if (!actions.empty()) out_ << (assign.empty() ? "" : ", ") << "actions: [" << actions << "]";
    out_ << "}\n";
  }

  // Only what differs from the presets: a file states its scene's own choices, each
  // at its place in the settings' tree (`default: {trainer: {trials: 30}}`).
  void Learning() {
    std::ostringstream section;
    for (const auto& [name, config] : spec_.configs) {
      const learning::LearnerConfig preset = learning::PresetConfig(name);  // throws for a name no file can hold
      const auto mine = learning::Settings(config), theirs = learning::Settings(preset);
      std::vector<std::pair<std::string, std::string>> entries;  // path, YAML value
      for (std::size_t i = 0; i < mine.size(); ++i)
        if (mine[i].value != theirs[i].value)
          entries.emplace_back(mine[i].name, mine[i].type == "string" ? Quote(mine[i].value) : mine[i].value);
      if (!entries.empty()) section << "  " << name << ": " << FlowMap(entries, "") << "\n";
    }
    if (!section.str().empty()) out_ << "learning:\n" << section.str();
  }

  // `{a: {b: 1, c: 2}, d: 3}` of the entries whose paths start with `prefix`, in order.
  static std::string FlowMap(const std::vector<std::pair<std::string, std::string>>& entries, const std::string& prefix) {
    std::string out;
    std::vector<std::string> done;
    for (const auto& [path, value] : entries) {
      if (path.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string rest = path.substr(prefix.size());
      const std::size_t dot = rest.find('.');
      const std::string key = rest.substr(0, dot);
      if (std::find(done.begin(), done.end(), key) != done.end()) continue;
      done.push_back(key);
      out += std::string(out.empty() ? "" : ", ") + key + ": " +
             (dot == std::string::npos ? value : FlowMap(entries, prefix + key + "."));
    }
    return "{" + out + "}";
  }

  void World() {
    const sim::WorldSpec& w = spec_.world;
    out_ << "world:\n"
         << "  gravity: " << Vec3(w.gravity) << "\n"
         << "  time_step: " << Num(w.time_step) << "\n"
         << "  table: {size: " << Vec3(w.table_size) << ", top: " << Num(w.table_top)
         << ", colour: " << Vec3(w.table_colour) << ", friction: " << Num(w.table_friction) << "}\n"
         << "  bodies:\n";
    for (const auto& b : w.bodies) {
      const char* shape = b.shape == sim::BodySpec::Shape::kBox ? "box" : b.shape == sim::BodySpec::Shape::kCylinder ? "cylinder" : "sphere";
      const int sizes = b.shape == sim::BodySpec::Shape::kBox ? 3 : b.shape == sim::BodySpec::Shape::kCylinder ? 2 : 1;
      out_ << "    - {name: " << Quote(b.name) << ", shape: " << shape << ", size: [";
      for (int k = 0; k < sizes; ++k) out_ << (k ? ", " : "") << Num(b.size[k]);
      out_ << "], mass: " << Num(b.mass) << ", position: " << Vec3(b.position) << ", yaw: " << Num(b.yaw)
           << ", colour: " << Vec3(b.colour) << ", friction: " << Num(b.friction)
           << ", restitution: " << Num(b.restitution) << "}\n";
    }
    if (!w.joints.empty()) {
      out_ << "  joints:\n";
      const sim::JointSpec unlimited;
      for (const auto& j : w.joints) {
        out_ << "    - name: " << Quote(j.name) << "\n"
             << "      type: " << (j.type == sim::JointSpec::Type::kRevolute ? "revolute" : "prismatic") << "\n"
             << "      parent: " << Quote(w.bodies.at(j.parent).name) << "\n"
             << "      child: " << Quote(w.bodies.at(j.child).name) << "\n"
             << "      anchor: " << Vec3(j.anchor) << "\n"
             << "      axis: " << Vec3(j.axis) << "\n";
        if (j.lower != unlimited.lower || j.upper != unlimited.upper)
          out_ << "      limits: [" << Num(j.lower) << ", " << Num(j.upper) << "]\n";
        out_ << "      motor: {mode: " << (j.motor.mode == sim::MotorSpec::Mode::kVelocity ? "velocity" : "force")
             << ", input: " << Quote(ha_.inputs.at(j.motor.input).name) << ", max_force: " << Num(j.motor.max_force)
             << (j.motor.gain != 1.0 ? ", gain: " + Num(j.motor.gain) : std::string())
             << (j.motor.deadband != 0.0 ? ", deadband: " + Num(j.motor.deadband) : std::string()) << "}\n";
        if (j.damping != 0.0) out_ << "      damping: " << Num(j.damping) << "\n";
        if (j.friction != 0.0) out_ << "      friction: " << Num(j.friction) << "\n";
      }
    }
    out_ << "  gripper: " << Quote(w.bodies.at(w.gripper).name) << "\n  observe:\n";
    for (std::size_t d = 0; d < w.observables.size(); ++d) {
      const sim::ObservableSpec& o = w.observables[d];
      using Kind = sim::ObservableSpec::Kind;
      const bool joint = o.kind == Kind::kJointPosition || o.kind == Kind::kJointVelocity;
      const char* quantity = o.kind == Kind::kJointPosition ? "position"
                             : o.kind == Kind::kJointVelocity ? "velocity"
                             : o.kind == Kind::kBodyRadius   ? "radius"
                             : o.kind == Kind::kBodyAzimuth  ? "azimuth"
                             : o.kind == Kind::kBodyX        ? "x"
                             : o.kind == Kind::kBodyY        ? "y"
                                                             : "z";
      out_ << "    " << Quote(Var(static_cast<int>(d))) << ": {"
           << (joint ? std::string("joint: ") + Quote(w.joints.at(o.index).name) : std::string("body: ") + Quote(w.bodies.at(o.index).name))
           << ", quantity: " << quantity << "}\n";
    }
    out_ << "  camera: {eye: " << Vec3(w.camera_eye) << ", target: " << Vec3(w.camera_target)
         << ", fov: " << Num(w.camera_fov) << "}\n";
  }

  const SceneSpec& spec_;
  const sim::HybridAutomaton& ha_;
  std::ostringstream out_;
};

}  // namespace

std::string WriteSceneYaml(const SceneSpec& spec) { return Writer(spec).Write(); }

}  // namespace anticipate::scenes
