#pragma once
// Typed options for registered components (optimizers, collision checkers). Each component
// declares its options with a type, a default and a one-line description; settings from a config
// file or the command line arrive as text with their source location and are checked against the
// declaration, so a typo or a wrong type is an error that lists what is valid.

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "sextic/support/error.hpp"

namespace sextic {

enum class OptionType { boolean, integer, real, text };

using OptionValue = std::variant<bool, std::int64_t, double, std::string>;

struct OptionSpec {
  std::string name;
  OptionType type = OptionType::real;
  OptionValue default_value;
  std::string description;
  std::vector<std::string> choices;  // for text options: the allowed values (empty = any)
  double minimum = -1e300;           // for numeric options, inclusive
  double maximum = 1e300;
};

// A setting as written by the user, before it is checked.
struct RawOption {
  std::string text;
  SourceLocation where;
};
using RawOptions = std::map<std::string, RawOption>;

std::string to_string(OptionType type);
std::string to_string(const OptionValue& value);

// Checked option values; every declared option is present (given or default).
class Options {
 public:
  Options() = default;
  // Throws InputError naming the option (as `field_prefix.NAME`) when a name is unknown, a value
  // does not parse as its type, is out of range or not among the choices.
  static Options resolve(const std::vector<OptionSpec>& specs, const RawOptions& given,
                         const std::string& field_prefix);

  bool boolean(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  double real(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::map<std::string, OptionValue>& values() const noexcept { return values_; }
  // Where the user set an option (empty when it has its default), for errors found later.
  SourceLocation where(const std::string& name) const;
  // Options the user set that the declaration left open (only where allow_extra was declared).
  const RawOptions& extra() const noexcept { return extra_; }

  // Resolve, but keep names that start with `extra_prefix` (e.g. "ipopt.") unchecked in extra().
  static Options resolve_with_extra(const std::vector<OptionSpec>& specs, const RawOptions& given,
                                    const std::string& field_prefix, const std::string& extra_prefix);

 private:
  const OptionValue& at(const std::string& name) const;
  std::map<std::string, OptionValue> values_;
  std::map<std::string, SourceLocation> where_;
  RawOptions extra_;
};

// "did you mean 'x'?" for a misspelt name, or "" when nothing is close.
std::string did_you_mean(const std::string& given, const std::vector<std::string>& valid);

}  // namespace sextic
