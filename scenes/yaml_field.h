#pragma once
// The YAML layer's helpers (internal to scenes/): a YAML node with its field path and
// line, and the context one file is read in (its name, the line of every field seen,
// the parameters and the name tables). Field::Fail gives the loader's messages
// "file:line: field: problem"; YamlContext::Check gives the same for a
// ValidationIssue found on the spec afterwards.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scenes/message_text.h"
#include "scenes/scene_error.h"
#include "scenes/validate.h"
#include "sim/polytope.h"

namespace anticipate::scenes {

class YamlContext {
 public:
  explicit YamlContext(std::string origin) : origin_(std::move(origin)) {}

  const std::string& origin() const { return origin_; }

  // Field paths to lines, recorded as fields are read (the first record wins). The
  // last field recorded is where a YAML library error is reported.
  void Record(const std::string& path, int line) {
    lines_.emplace(path, line);
    last_path_ = path;
    last_line_ = line;
  }
  const std::string& last_path() const { return last_path_; }
  int last_line() const { return last_line_; }
  // The line of `path`, or of its nearest recorded ancestor ("a.b[2]" -> "a.b" -> "a" -> "").
  int LineOf(const std::string& path) const;

  [[noreturn]] void Fail(int line, const std::string& path, const std::string& problem) const;
  // Throws SceneError for the first issue, if there is one.
  void Check(const std::vector<ValidationIssue>& issues) const;

  // Name tables, filled as the file is read; the parts parsed later resolve names here.
  std::map<std::string, double> parameters;
  std::map<std::string, int> variables;
  std::map<std::string, int> inputs;
  std::string VariableName(int index) const;

 private:
  std::string origin_;
  std::map<std::string, int> lines_;
  std::string last_path_;
  int last_line_ = 1;
};

// `text` with control bytes (a NUL, a newline, ...) written as \xNN, so that a message
// quoting a key or value from the file is printed whole and on one line.
std::string Printable(const std::string& text);

// A YAML node with where it came from.
class Field {
 public:
  Field(YAML::Node node, std::string path, YamlContext* context, int line);

  [[noreturn]] void Fail(const std::string& problem) const { context_->Fail(line_, path_, problem); }

  bool Present() const { return node_ && !node_.IsNull(); }
  bool IsList() const { return node_ && node_.IsSequence(); }
  bool IsMap() const { return node_ && node_.IsMap(); }
  const std::string& path() const { return path_; }
  YamlContext& context() const { return *context_; }

  Field Child(const std::string& key) const;
  Field Required(const std::string& key) const;
  void RequireMap() const;
  // Every key must be in `allowed` (the message lists them in this order).
  void Keys(const std::vector<std::string>& allowed) const;
  void Keys(std::initializer_list<const char*> allowed) const;
  // A list's items; fails beyond `max_items` (a scene's count limits, validate.h).
  std::vector<Field> Items(std::size_t max_items = 100000) const;
  // A mapping's entries in file order; a repeated key or a key that is not a plain
  // scalar (a list or mapping used as a key) fails at the key's line.
  std::vector<std::pair<std::string, Field>> Entries() const;
  std::string String() const;
  bool Bool() const;
  // A number, or an expression of numbers, pi and the scene's parameters.
  double Number() const;
  int Integer(int lo, int hi) const;

  // The index of a state variable named `name`; fails here if there is none.
  int Variable(const std::string& name) const;

 private:
  std::string Join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string Describe() const;
  // The mapping's (key node, key text) pairs, checked as Entries() documents.
  std::vector<std::pair<YAML::Node, std::string>> CheckedKeys() const;
  double Evaluate(const std::map<std::string, double>& parameters) const;

  YAML::Node node_;
  std::string path_;
  YamlContext* context_;
  int line_;
};

}  // namespace anticipate::scenes
