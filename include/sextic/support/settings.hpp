#pragma once
// Typed settings, declared once. A solver keeps its settings in a plain struct whose default member
// initializers are the defaults; a SettingsTable binds each option's name, description and range to
// a member. From that one declaration come the option specs (validation, messages, `sextic list`)
// and the reading of checked Options into the struct. Enumerated choices (selection, crossover, a
// problem form) are mapped from their names to enum values here, once, when the solver is built.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sextic/support/options.hpp"

namespace sextic {

// An enum's names, in the order `sextic list` shows them.
template <class Enum>
using Choices = std::vector<std::pair<std::string, Enum>>;

template <class Enum>
const std::string& choice_name(const Choices<Enum>& choices, Enum value) {
  for (const auto& [name, v] : choices)
    if (v == value) return name;
  throw std::logic_error("an enum value without a name");
}

template <class Settings>
class SettingsTable {
 public:
  SettingsTable& integer(std::string name, std::int64_t Settings::*member, std::string description, double minimum,
                         double maximum) {
    const std::string key = name;
    OptionSpec spec{std::move(name), OptionType::integer, Settings{}.*member, std::move(description), {}, minimum,
                    maximum};
    return add(std::move(spec), [member, n = key](const Options& o, Settings& s) { s.*member = o.integer(n); });
  }
  SettingsTable& real(std::string name, double Settings::*member, std::string description, double minimum,
                      double maximum) {
    const std::string key = name;
    OptionSpec spec{std::move(name), OptionType::real, Settings{}.*member, std::move(description), {},
                    minimum,         maximum};
    return add(std::move(spec), [member, n = key](const Options& o, Settings& s) { s.*member = o.real(n); });
  }
  SettingsTable& boolean(std::string name, bool Settings::*member, std::string description) {
    const std::string key = name;
    OptionSpec spec{std::move(name), OptionType::boolean, Settings{}.*member, std::move(description), {}};
    return add(std::move(spec), [member, n = key](const Options& o, Settings& s) { s.*member = o.boolean(n); });
  }
  // `allowed`: the values it may take (empty: any text).
  SettingsTable& text(std::string name, std::string Settings::*member, std::string description,
                      std::vector<std::string> allowed = {}) {
    const std::string key = name;
    OptionSpec spec{std::move(name), OptionType::text, Settings{}.*member, std::move(description), std::move(allowed)};
    return add(std::move(spec), [member, n = key](const Options& o, Settings& s) { s.*member = o.text(n); });
  }
  template <class Enum>
  SettingsTable& choice(std::string name, Enum Settings::*member, Choices<Enum> choices, std::string description) {
    const std::string key = name;
    OptionSpec spec{
        std::move(name), OptionType::text, choice_name(choices, Settings{}.*member), std::move(description), {}};
    for (const auto& [choice, value] : choices) spec.choices.push_back(choice);
    return add(std::move(spec), [member, n = key, choices](const Options& o, Settings& s) {
      const std::string& given = o.text(n);
      for (const auto& [choice, value] : choices)
        if (choice == given) s.*member = value;
    });
  }
  // Options declared elsewhere and read by the solver itself (shared groups such as start points).
  SettingsTable& extra(std::vector<OptionSpec> specs) {
    for (OptionSpec& spec : specs) fields_.push_back({std::move(spec), nullptr});
    return *this;
  }

  std::vector<OptionSpec> specs() const {
    std::vector<OptionSpec> out;
    for (const Field& f : fields_) out.push_back(f.spec);
    return out;
  }
  // `options` must have been resolved against specs().
  Settings read(const Options& options) const {
    Settings settings;
    for (const Field& f : fields_)
      if (f.read) f.read(options, settings);
    return settings;
  }

 private:
  struct Field {
    OptionSpec spec;
    std::function<void(const Options&, Settings&)> read;
  };
  SettingsTable& add(OptionSpec spec, std::function<void(const Options&, Settings&)> read) {
    fields_.push_back({std::move(spec), std::move(read)});
    return *this;
  }
  std::vector<Field> fields_;
};

}  // namespace sextic
