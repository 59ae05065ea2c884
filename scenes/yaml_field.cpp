#include "scenes/yaml_field.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "sim/expression.h"

namespace anticipate::scenes {

int YamlContext::LineOf(const std::string& path) const {
  std::string p = path;
  while (true) {
    const auto it = lines_.find(p);
    if (it != lines_.end()) return it->second;
    if (p.empty()) return 1;
    const std::size_t cut = p.back() == ']' ? p.rfind('[') : p.rfind('.');
    p = cut == std::string::npos ? "" : p.substr(0, cut);
  }
}

std::string Printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", b);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

void YamlContext::Fail(int line, const std::string& path, const std::string& problem) const {
  std::ostringstream out;
  out << origin_ << ":" << line << ": " << (path.empty() ? "(top level)" : path) << ": " << problem;
  throw SceneError(Printable(out.str()));
}

void YamlContext::Check(const std::vector<ValidationIssue>& issues) const {
  if (issues.empty()) return;
  Fail(LineOf(issues.front().path), issues.front().path, issues.front().message);
}

std::string YamlContext::VariableName(int index) const {
  for (const auto& [name, i] : variables)
    if (i == index) return name;
  return "?";
}

namespace {
// An explicit tag: anything but "?" (plain or untagged) and "!" (quoted).
bool IsTagged(const YAML::Node& node) {
  if (!node) return false;
  const std::string& tag = node.Tag();
  return !tag.empty() && tag != "?" && tag != "!";
}
}  // namespace

Field::Field(YAML::Node node, std::string path, YamlContext* context, int line)
    : node_(std::move(node)), path_(std::move(path)), context_(context), line_(line) {
  if (node_ && node_.Mark().line >= 0) line_ = node_.Mark().line + 1;
  context_->Record(path_, line_);
  // "?" (plain or untagged) and "!" (quoted) are the only tags of the plain core
  // schema; an explicit one (`!!null b`, `!!binary u`) would be read as its text and
  // its meaning silently dropped.
  if (IsTagged(node_)) {
    const std::string& tag = node_.Tag();
    const std::string core = "tag:yaml.org,2002:";
    const std::string shown = tag.compare(0, core.size(), core) == 0 ? "!!" + tag.substr(core.size()) : tag;
    Fail("YAML tag '" + shown + "' is not accepted; write the plain value");
  }
}

Field Field::Child(const std::string& key) const {
  // A const lookup, and only in a mapping: yaml-cpp's non-const operator[] would turn
  // a list into a mapping or throw on a scalar.
  const YAML::Node& node = node_;
  return Field(node_.IsMap() ? node[key] : YAML::Node(), Join(key), context_, line_);
}

Field Field::Required(const std::string& key) const {
  RequireMap();
  Field child = Child(key);
  if (!child.Present()) Fail("missing field '" + key + "'");
  return child;
}

void Field::RequireMap() const {
  if (!node_.IsMap()) Fail("expected a mapping, got " + Describe());
}

std::vector<std::pair<YAML::Node, std::string>> Field::CheckedKeys() const {
  RequireMap();
  std::vector<std::pair<YAML::Node, std::string>> keys;
  std::set<std::string> seen;
  for (const auto& item : node_) {
    if (!item.first.IsScalar())
      Field(item.first, path_, context_, line_)
          .Fail("a key must be a plain name, got " +
                std::string(item.first.IsSequence() ? "a list" : item.first.IsMap() ? "a mapping" : "nothing"));
    const std::string& key = item.first.Scalar();
    if (IsTagged(item.first)) Field(item.first, Join(key), context_, line_);  // refuses it (Field records no line first)
    // yaml-cpp keeps every entry but a lookup finds only the first: a repeated key
    // would silently lose its later values.
    if (!seen.insert(key).second) Field(item.first, Join(key), context_, line_).Fail("repeated key '" + key + "'");
    keys.emplace_back(item.first, key);
  }
  return keys;
}

void Field::Keys(const std::vector<std::string>& allowed) const {
  for (const auto& [node, key] : CheckedKeys()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      Field(node, Join(key), context_, line_).Fail("unknown key '" + key + "' (expected one of: " + list + ")");
    }
  }
}

void Field::Keys(std::initializer_list<const char*> allowed) const {
  Keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

std::vector<Field> Field::Items(std::size_t max_items) const {
  if (!node_.IsSequence()) Fail("expected a list, got " + Describe());
  if (node_.size() > max_items)
    Fail(std::to_string(node_.size()) + " items, more than the " + std::to_string(max_items) + " allowed");
  std::vector<Field> items;
  std::size_t i = 0;
  for (const auto& item : node_) {
    items.emplace_back(item, path_ + "[" + std::to_string(i) + "]", context_, line_);
    ++i;
  }
  return items;
}

std::vector<std::pair<std::string, Field>> Field::Entries() const {
  std::vector<std::pair<std::string, Field>> entries;
  const auto keys = CheckedKeys();
  std::size_t i = 0;
  for (const auto& item : node_) {
    const std::string& key = keys[i++].second;
    entries.emplace_back(key, Field(item.second, Join(key), context_, line_));
  }
  return entries;
}

std::string Field::String() const {
  if (!node_.IsScalar()) Fail("expected a string, got " + Describe());
  return node_.Scalar();
}

bool Field::Bool() const {
  if (!node_.IsScalar()) Fail("expected true or false, got " + Describe());
  const std::string& s = node_.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  Fail("expected true or false, got '" + s + "'");
}

double Field::Number() const { return Evaluate(context_->parameters); }

double Field::Evaluate(const std::map<std::string, double>& parameters) const {
  if (!node_.IsScalar()) Fail("expected a number, got " + Describe());
  const std::string& s = node_.Scalar();
  std::string lower = s;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".nan" || lower == "nan" || lower == ".inf" || lower == "-.inf" || lower == "inf")
    Fail("value '" + s + "' is not a finite number");
  try {
    return sim::EvaluateExpression(s, parameters);
  } catch (const sim::ExpressionError& e) {
    Fail(std::string("value '") + s + "': " + e.what());
  }
}

int Field::Integer(int lo, int hi) const {
  const double v = Evaluate({});  // integers take no parameters, as before
  if (v != std::floor(v) || v < lo || v > hi)
    Fail("value '" + node_.Scalar() + "' must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(v);
}

int Field::Variable(const std::string& name) const {
  const auto it = context_->variables.find(name);
  if (it == context_->variables.end()) Fail("unknown variable '" + name + "'");
  return it->second;
}

std::string Field::Describe() const {
  if (!node_ || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list";
  return "a mapping";
}

}  // namespace anticipate::scenes
