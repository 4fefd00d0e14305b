#pragma once
// Reading YAML with errors that name the file, line, column and the dotted path of the field.
// Shared by the scenario and the bench-suite loaders.

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sextic/support/error.hpp"
#include "sextic/support/expression.hpp"
#include "sextic/support/options.hpp"

namespace sextic::detail {

inline std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    default: return "an undefined value";
  }
}

inline std::string indexed(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

// Walks the YAML tree and turns every problem into an InputError with file, line, column and the
// dotted path of the field.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  SourceLocation where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    SourceLocation loc{file_, 0, 0};
    if (mark.line >= 0) loc.line = mark.line + 1;
    if (mark.column >= 0) loc.column = mark.column + 1;
    return loc;
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& message) const {
    throw InputError(where(node), field, message);
  }

  void expect_map(const YAML::Node& node, const std::string& field) const {
    if (!node.IsMap()) fail(node, field, "expected a mapping, got " + describe(node));
  }

  // Rejects unknown and duplicated keys; `allowed` lists the valid ones.
  void check_keys(const YAML::Node& map, const std::string& field, const std::vector<std::string>& allowed) const {
    expect_map(map, field);
    std::set<std::string> seen;
    for (const auto& item : map) {
      const std::string key = item.first.as<std::string>();
      const std::string path = field.empty() ? key : field + "." + key;
      if (!seen.insert(key).second) fail(item.first, path, "duplicated key");
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string valid;
        for (const auto& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
        fail(item.first, path, "unknown field" + did_you_mean(key, allowed) + "; valid fields: " + valid);
      }
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& field) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined() || node.IsNull()) fail(map, join(field, key), "missing required field");
    return node;
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a number, got " + describe(node));
    try {
      return evaluate_expression(node.Scalar());
    } catch (const std::invalid_argument& e) {
      fail(node, field, std::string("expected a number or expression: ") + e.what());
    }
  }

  double positive(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (!(value > 0.0)) fail(node, field, "must be positive, got " + node.Scalar());
    return value;
  }

  double non_negative(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (value < 0.0) fail(node, field, "must not be negative, got " + node.Scalar());
    return value;
  }

  std::int64_t integer(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (value != std::floor(value) || std::abs(value) > 9.0e15)
      fail(node, field, "expected a whole number, got " + node.Scalar());
    return static_cast<std::int64_t>(value);
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a name, got " + describe(node));
    return node.Scalar();
  }

  // A name from a fixed list, as its value; anything else fails with the list, in the given order.
  template <class T>
  T choice(const YAML::Node& node, const std::string& field,
           std::initializer_list<std::pair<const char*, T>> choices) const {
    const std::string name = text(node, field);
    std::string names;
    for (const auto& [key, value] : choices) {
      if (name == key) return value;
      names += (names.empty() ? "" : ", ") + std::string(key);
    }
    fail(node, field, "'" + name + "' is not one of: " + names);
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& field, std::size_t expected,
                              const std::string& what) const {
    if (!node.IsSequence()) fail(node, field, "expected a list of " + what + ", got " + describe(node));
    if (expected != 0 && node.size() != expected)
      fail(node, field, "expected " + std::to_string(expected) + " " + what + ", got " + std::to_string(node.size()));
    std::vector<double> values;
    for (std::size_t i = 0; i < node.size(); ++i) values.push_back(number(node[i], indexed(field, i)));
    return values;
  }

  // A scalar applying to every joint, or a list with one value per joint.
  std::vector<double> per_joint(const YAML::Node& node, const std::string& field, std::size_t joints) const {
    if (node.IsScalar()) return std::vector<double>(joints, number(node, field));
    return numbers(node, field, joints, "values (one per joint)");
  }

  const std::string& file() const noexcept { return file_; }

 private:
  std::string file_;
};

inline RawOptions read_options(const Reader& r, const YAML::Node& node, const std::string& field) {
  RawOptions options;
  if (!node.IsDefined() || node.IsNull()) return options;
  r.expect_map(node, field);
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (!seen.insert(key).second) r.fail(item.first, field + "." + key, "duplicated key");
    if (item.second.IsSequence()) {
      // A list of option groups (a chain's stages): KEY.INDEX.OPTION for each.
      if (item.second.size() == 0)
        r.fail(item.second, field + "." + key,
               "is an empty list: give at least one map of options (a chain's stages, each with its optimizer)");
      for (std::size_t i = 0; i < item.second.size(); ++i) {
        const YAML::Node group = item.second[i];
        const std::string prefix = key + "." + std::to_string(i);
        r.expect_map(group, field + "." + prefix);
        for (const auto& sub : group) {
          const std::string name = prefix + "." + sub.first.as<std::string>();
          if (sub.second.IsSequence() && sub.first.as<std::string>() == key)
            r.fail(sub.second, field + "." + name, "a chain cannot hold a chain (a stage has no " + key + " of its own)");
          if (!sub.second.IsScalar())
            r.fail(sub.second, field + "." + name, "expected a single value, got " + describe(sub.second));
          if (!options.emplace(name, RawOption{sub.second.Scalar(), r.where(sub.second)}).second)
            r.fail(sub.first, field + "." + name, "duplicated key");
        }
      }
      continue;
    }
    if (!item.second.IsScalar())
      r.fail(item.second, field + "." + key,
             "expected a single value or a list of option maps, got " + describe(item.second));
    options[key] = RawOption{item.second.Scalar(), r.where(item.second)};
  }
  return options;
}

}  // namespace sextic::detail
