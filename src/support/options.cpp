#include "sextic/support/options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sextic/support/expression.hpp"

namespace sextic {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

OptionValue parse_value(const OptionSpec& spec, const RawOption& raw, const std::string& field) {
  const std::string& text = raw.text;
  switch (spec.type) {
    case OptionType::boolean:
      if (text == "true" || text == "yes" || text == "on" || text == "1") return true;
      if (text == "false" || text == "no" || text == "off" || text == "0") return false;
      throw InputError(raw.where, field, "expected true or false, got '" + text + "'");
    case OptionType::integer: {
      double value = 0.0;
      try {
        value = evaluate_expression(text);
      } catch (const std::invalid_argument& e) {
        throw InputError(raw.where, field, std::string("expected an integer: ") + e.what());
      }
      if (value != std::floor(value) || std::abs(value) > 9.0e15)
        throw InputError(raw.where, field, "expected an integer, got '" + text + "'");
      if (value < spec.minimum || value > spec.maximum) {
        std::ostringstream range;
        range << "must be in [" << spec.minimum << ", " << spec.maximum << "], got " << text;
        throw InputError(raw.where, field, range.str());
      }
      return static_cast<std::int64_t>(value);
    }
    case OptionType::real: {
      double value = 0.0;
      try {
        value = evaluate_expression(text);
      } catch (const std::invalid_argument& e) {
        throw InputError(raw.where, field, std::string("expected a number: ") + e.what());
      }
      if (value < spec.minimum || value > spec.maximum) {
        std::ostringstream range;
        range << "must be in [" << spec.minimum << ", " << spec.maximum << "], got " << text;
        throw InputError(raw.where, field, range.str());
      }
      return value;
    }
    case OptionType::text:
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
        std::string hint = did_you_mean(text, spec.choices);
        throw InputError(raw.where, field, "'" + text + "' is not one of: " + join(spec.choices) + hint);
      }
      return text;
  }
  throw std::logic_error("unhandled option type");
}

}  // namespace

std::string to_string(OptionType type) {
  switch (type) {
    case OptionType::boolean: return "bool";
    case OptionType::integer: return "int";
    case OptionType::real: return "real";
    case OptionType::text: return "string";
  }
  return "?";
}

std::string to_string(const OptionValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, bool>)
          return v ? "true" : "false";
        else if constexpr (std::is_same_v<V, std::string>)
          return v;
        else {
          std::ostringstream out;
          out << v;
          return out.str();
        }
      },
      value);
}

std::string did_you_mean(const std::string& given, const std::vector<std::string>& valid) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, given.size() / 3) + 1;
  for (const auto& name : valid) {
    const std::size_t d = edit_distance(given, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

Options Options::resolve(const std::vector<OptionSpec>& specs, const RawOptions& given,
                         const std::string& field_prefix) {
  return resolve_with_extra(specs, given, field_prefix, "");
}

Options Options::resolve_with_extra(const std::vector<OptionSpec>& specs, const RawOptions& given,
                                    const std::string& field_prefix, const std::string& extra_prefix) {
  Options options;
  for (const auto& spec : specs) options.values_[spec.name] = spec.default_value;
  std::vector<std::string> names;
  for (const auto& spec : specs) names.push_back(spec.name);
  for (const auto& [name, raw] : given) {
    const std::string field = field_prefix.empty() ? name : field_prefix + "." + name;
    if (!extra_prefix.empty() && name.rfind(extra_prefix, 0) == 0) {
      options.extra_[name.substr(extra_prefix.size())] = raw;
      continue;
    }
    const std::string& key = name;  // clang 14 cannot capture a structured binding
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec& s) { return s.name == key; });
    if (spec == specs.end()) {
      const std::string valid = names.empty() ? "none" : join(names);
      throw InputError(raw.where, field, "unknown option" + did_you_mean(name, names) + "; valid options: " + valid);
    }
    options.values_[name] = parse_value(*spec, raw, field);
    options.where_[name] = raw.where;
  }
  return options;
}

SourceLocation Options::where(const std::string& name) const {
  const auto it = where_.find(name);
  return it == where_.end() ? SourceLocation{} : it->second;
}

const OptionValue& Options::at(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::out_of_range("option '" + name + "' was not declared");
  return it->second;
}

bool Options::boolean(const std::string& name) const { return std::get<bool>(at(name)); }
std::int64_t Options::integer(const std::string& name) const { return std::get<std::int64_t>(at(name)); }
double Options::real(const std::string& name) const {
  const OptionValue& v = at(name);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
const std::string& Options::text(const std::string& name) const { return std::get<std::string>(at(name)); }

}  // namespace sextic
