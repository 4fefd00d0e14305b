#include "sextic/optimizers/chain.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sextic {
namespace {

const char* kField = "optimizer.options.stages";

std::string point_text(const std::vector<double>& x) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (std::size_t i = 0; i < x.size(); ++i) out << (i ? "," : "") << x[i];
  return out.str();
}

bool has_option(const std::vector<OptionSpec>& specs, const std::string& name, const std::string& choice = {}) {
  for (const OptionSpec& s : specs)
    if (s.name == name)
      return choice.empty() || std::find(s.choices.begin(), s.choices.end(), choice) != s.choices.end();
  return false;
}

}  // namespace

std::vector<ChainStage> ChainOptimizer::parse(const Options& options) {
  std::map<std::size_t, ChainStage> by_index;
  for (const auto& [name, raw] : options.extra()) {
    const std::size_t dot = name.find('.');
    const std::string index_text = name.substr(0, dot);
    const bool numeric = !index_text.empty() && std::all_of(index_text.begin(), index_text.end(), ::isdigit);
    if (!numeric || dot == std::string::npos || dot + 1 == name.size())
      throw InputError(raw.where, std::string(kField) + "." + name,
                       "expected stages.INDEX.OPTION (e.g. stages.0.optimizer)");
    const std::size_t index = std::stoul(index_text);
    if (index > 1000) throw InputError(raw.where, std::string(kField) + "." + name, "at most 1000 stages");
    ChainStage& stage = by_index[index];
    const std::string key = name.substr(dot + 1);
    if (stage.where.file.empty()) stage.where = raw.where;  // the stage's first option, until its optimizer
    if (key == "optimizer") {
      stage.optimizer = raw.text;
      stage.where = raw.where;
    } else if (key == "share") {
      const Options share = Options::resolve({{"share", OptionType::real, 0.0, "", {}, 0, 1}}, {{"share", raw}},
                                             std::string(kField) + "." + index_text);
      stage.share = share.real("share");
      // 0 is how an unset share is kept; given, it would silently become an equal part of the rest.
      if (stage.share == 0.0)
        throw InputError(raw.where, std::string(kField) + "." + name,
                         "a share must be above 0 (leave it out for an equal part of what the other stages leave)");
    } else {
      stage.options[key] = raw;
    }
  }
  std::vector<ChainStage> stages;
  std::size_t expected = 0;
  for (auto& [index, stage] : by_index) {
    const std::string field = std::string(kField) + "." + std::to_string(index);
    const SourceLocation where = stage.where;
    if (index != expected) throw InputError(where, field, "stages are numbered 0, 1, 2, ... without gaps");
    if (stage.optimizer.empty()) throw InputError(where, field + ".optimizer", "every stage needs an optimizer");
    ++expected;
    stages.push_back(std::move(stage));
  }
  if (stages.empty())
    throw InputError({}, kField, "a chain needs stages, e.g. stages.0.optimizer=cmaes stages.1.optimizer=nlopt");
  return stages;
}

ChainOptimizer::ChainOptimizer(std::vector<ChainStage> stages) {
  double given = 0.0;
  std::size_t open = 0;
  for (const ChainStage& s : stages) {
    given += s.share;
    if (s.share == 0.0) ++open;
  }
  if (given > 1.0 + 1e-12)
    throw InputError(stages.front().where, std::string(kField), "the stages' shares add up to more than 1");
  for (std::size_t i = 0; i < stages.size(); ++i) {
    ChainStage& s = stages[i];
    const std::string field = std::string(kField) + "." + std::to_string(i);
    const OptimizerEntry* entry = &find_optimizer(s.optimizer, s.where, field + ".optimizer");
    if (entry->traits.runs_others) throw InputError(s.where, field + ".optimizer", "a chain cannot hold a chain");
    Stage stage;
    stage.share = s.share > 0.0 ? s.share : (open > 0 ? (1.0 - given) / static_cast<double>(open) : 0.0);
    stage.specs = entry->options;
    stage.start_given = has_option(entry->options, "start", "given") && has_option(entry->options, "start_point");
    stage.start_best = has_option(entry->options, "start", "best");
    // Validate now (the start point added at run time is checked then).
    (void)entry->build(s.options, field);
    stage.spec = std::move(s);
    stages_.push_back(std::move(stage));
  }
}

StopReason ChainOptimizer::minimize(Objective& objective, std::uint64_t seed) {
  const OptimizerRegistry& registry = OptimizerRegistry::instance();  // the stages' entries, found at construction
  const std::int64_t total = objective.remaining();
  const bool limited = total != std::numeric_limits<std::int64_t>::max();
  reasons_.clear();
  StopReason last;
  double spent_share = 0.0;
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    const Stage& stage = stages_[i];
    const std::string field = std::string(kField) + "." + std::to_string(i);
    const OptimizerEntry* entry = registry.find(stage.spec.optimizer);
    RawOptions raw = stage.spec.options;
    // From the second stage on, start from the best point so far, unless the stage says otherwise.
    if (i > 0 && !objective.best_point().empty() && !raw.count("start")) {
      if (stage.start_given) {
        raw["start"] = RawOption{"given", {}};
        raw["start_point"] = RawOption{point_text(objective.best_point()), {}};
      } else if (stage.start_best) {
        raw["start"] = RawOption{"best", {}};
      }
    }
    std::unique_ptr<Optimizer> optimizer = entry->build(raw, field);
    spent_share += stage.share;
    // The last stage takes whatever is left; the others end at their cumulative share.
    const bool final_stage = i + 1 == stages_.size();
    if (limited && !final_stage)
      objective.set_stage_limit(
          std::max<std::int64_t>(objective.evaluations() + 1,
                                 static_cast<std::int64_t>(std::llround(spent_share * static_cast<double>(total)))));
    else
      objective.set_stage_limit(0);
    objective.begin_stage(static_cast<std::int64_t>(i));
    // Each stage's seed differs, and all follow from the run's.
    last = optimizer->minimize(objective, seed + 0x9e3779b97f4a7c15ULL * (i + 1));
    const std::optional<StopReason> budget = objective.budget_stop_reason();
    reasons_.push_back(budget ? budget->name() : last.name());
    objective.set_stage_limit(0);
    if (objective.done()) return {};  // the run's own budget (or a signal) ended it
  }
  return last;
}

std::map<std::string, OptionValue> ChainOptimizer::resolved_options() const {
  std::map<std::string, OptionValue> out;
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    const std::string key = "stages." + std::to_string(i) + ".";
    out[key + "optimizer"] = stages_[i].spec.optimizer;
    out[key + "share"] = stages_[i].share;
    if (i < reasons_.size()) out[key + "stop_reason"] = reasons_[i];
  }
  return out;
}

std::vector<std::string> ChainOptimizer::stage_optimizers(const RawOptions& options) {
  std::vector<std::string> names;
  for (const auto& [name, value] : options) {
    const std::size_t dot = name.find('.'), last = name.rfind('.');
    if (name.rfind("stages.", 0) == 0 && dot != last && name.substr(last + 1) == "optimizer")
      names.push_back(value.text);
  }
  return names;
}

OptimizerEntry ChainOptimizer::registry_entry() {
  OptimizerEntry entry;
  entry.name = "chain";
  entry.description =
      "stages run one after the other, each from the best point so far, with its own optimizer, "
      "options and share of the budget (stages.I.optimizer, stages.I.share, stages.I.OPTION)";
  entry.passthrough_prefix = "stages.";
  entry.make = [](const Options& o) { return std::make_unique<ChainOptimizer>(parse(o)); };
  entry.traits.runs_others = true;
  entry.inner_optimizers = stage_optimizers;
  return entry;
}

}  // namespace sextic
