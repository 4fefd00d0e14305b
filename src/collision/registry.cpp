#include <algorithm>

#include "sextic/collision.hpp"
#include "sextic/superquadric.hpp"

namespace sextic {

CheckerRegistry::CheckerRegistry() {
  add({"superquadric",
       "the paper's test: each link segment against the exponent-8 superquadric inside each box "
       "(inflated by the link radius); clearance is the first-order distance (mm) to that surface",
       {},
       [](const World& world, const Options&) { return std::make_unique<SuperquadricChecker>(world); }});
}

CheckerRegistry& CheckerRegistry::instance() {
  static CheckerRegistry registry;
  return registry;
}

void CheckerRegistry::add(CheckerEntry entry) {
  const auto same = [&](const CheckerEntry& e) { return e.name == entry.name; };
  if (std::any_of(entries_.begin(), entries_.end(), same))
    throw std::invalid_argument("collision checker '" + entry.name + "' is registered twice");
  entries_.push_back(std::move(entry));
}

const CheckerEntry* CheckerRegistry::find(std::string_view name) const {
  for (const auto& entry : entries_)
    if (entry.name == name) return &entry;
  return nullptr;
}

std::vector<std::string> CheckerRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& entry : entries_) out.push_back(entry.name);
  return out;
}

std::unique_ptr<CollisionChecker> make_checker(const std::string& name, const World& world,
                                               const RawOptions& options, const SourceLocation& where) {
  const CheckerRegistry& registry = CheckerRegistry::instance();
  const CheckerEntry* entry = registry.find(name);
  if (!entry) {
    std::string valid;
    for (const auto& n : registry.names()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError(where, "collision",
                     "unknown collision checker '" + name + "'" + did_you_mean(name, registry.names()) +
                         "; available: " + valid);
  }
  return entry->make(world, Options::resolve(entry->options, options, "collision.options"));
}

}  // namespace sextic
