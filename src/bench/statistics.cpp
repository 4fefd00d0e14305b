#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <map>
#include <numeric>
#include <sstream>
#include <unistd.h>

#include "sextic/bench/bench.hpp"

namespace sextic::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v, int precision = 5) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << v;
  return out.str();
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : "";
  std::ostringstream out;
  out << std::setprecision(10) << v;
  return out.str();
}

// Ranks (1 = best, lowest value), ties sharing the mean of their ranks.
std::vector<double> ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> r(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double mean = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = mean;
    i = j + 1;
  }
  return r;
}

// "f_theta,f_c" as written in result.json, shortened for a table ("mixed" stays).
std::string reference_text(const std::string& reference) {
  const std::size_t comma = reference.find(',');
  if (comma == std::string::npos) return reference;
  return fmt(std::stod(reference.substr(0, comma)), 3) + ", " + fmt(std::stod(reference.substr(comma + 1)), 1);
}

void write_file(const std::filesystem::path& path, const std::string& content) {
  const auto temp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << content;
    if (!out.flush()) throw InputError({path.string(), 0, 0}, "", "cannot write the file");
  }
  std::filesystem::rename(temp, path);
}

}  // namespace

namespace {

// The multi-objective part of a group: only groups with at least one run that has a front.
void summarize_fronts(const std::vector<RunRecord>& group, GroupStats& g) {
  std::vector<double> volumes, sizes, best, best_certified;
  for (const auto& r : group) {
    if (!r.hypervolume) continue;
    ++g.fronts;
    if (g.hv_reference.empty())
      g.hv_reference = r.hypervolume_reference;
    else if (g.hv_reference != r.hypervolume_reference)
      g.hv_reference = "mixed";
  }
  if (g.fronts == 0) return;
  for (const auto& r : group) {
    // A failed run has no front: no hypervolume and no F, as an infeasible run has F = 0.
    volumes.push_back(r.hypervolume && std::isfinite(*r.hypervolume) ? *r.hypervolume : 0.0);
    sizes.push_back(static_cast<double>(r.front.size()));
    double b = 0.0, c = 0.0;
    for (const FrontPoint& p : r.front) {
      b = std::min(b, p.fitness);
      if (p.certified) c = std::min(c, p.fitness);
    }
    best.push_back(b);
    // Only fronts whose points were checked say anything about certification (a failed run's empty
    // front counts as F = 0, as for the hypervolume).
    const bool checked =
        r.front.empty() || std::any_of(r.front.begin(), r.front.end(), [](const FrontPoint& p) { return p.checked; });
    if (checked) best_certified.push_back(c);
  }
  g.hv_best = *std::max_element(volumes.begin(), volumes.end());
  g.hv_worst = *std::min_element(volumes.begin(), volumes.end());
  g.hv_q1 = quantile(volumes, 0.25);
  g.hv_median = quantile(volumes, 0.5);
  g.hv_q3 = quantile(volumes, 0.75);
  g.median_front_size = quantile(sizes, 0.5);
  g.median_front_best = quantile(best, 0.5);
  g.median_front_best_certified =
      best_certified.empty() ? std::numeric_limits<double>::quiet_NaN() : quantile(best_certified, 0.5);
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double w = position - static_cast<double>(lo);
  if (w == 0.0) return values[lo];
  return values[lo] + w * (values[hi] - values[lo]);
}

double best_at(const RunRecord& run, std::int64_t evaluations) {
  double best = kInf;
  for (const auto& h : run.history) {
    if (h.evaluations > evaluations) break;
    best = h.best_fitness;
  }
  return best;
}

TargetResult expected_running_time(const std::vector<RunRecord>& runs, double target) {
  TargetResult t;
  t.target = target;
  double evaluations = 0.0, seconds = 0.0;
  for (const auto& run : runs) {
    bool reached = false;
    for (const auto& h : run.history)
      if (h.best_fitness <= target) {
        evaluations += static_cast<double>(h.evaluations);
        seconds += h.seconds;
        reached = true;
        break;
      }
    if (reached) {
      ++t.successes;
    } else {  // an unsuccessful run costs its whole budget
      evaluations += static_cast<double>(run.evaluations);
      seconds += run.wall_seconds;
    }
  }
  t.ert_evaluations = t.successes ? evaluations / static_cast<double>(t.successes) : kInf;
  t.ert_seconds = t.successes ? seconds / static_cast<double>(t.successes) : kInf;
  return t;
}

Report summarize(const Suite& suite, const std::vector<RunRecord>& runs) {
  Report report;
  std::map<std::tuple<std::string, std::string, std::int64_t>, std::vector<RunRecord>> grouped;
  std::map<std::string, double> observed_best;
  for (const auto& r : runs) {
    grouped[{r.scenario, r.solver, r.budget}].push_back(r);
    if (r.feasible)
      observed_best[r.scenario] =
          std::min(observed_best.count(r.scenario) ? observed_best[r.scenario] : 0.0, r.fitness);
  }
  std::map<std::string, double> best_known;
  for (const auto& scenario : suite.scenarios) {
    double f = scenario.best_known.value_or(0.0);
    if (observed_best.count(scenario.name)) f = std::min(f, observed_best[scenario.name]);
    best_known[scenario.name] = f;
    report.best_known.emplace_back(scenario.name, f);
  }
  for (const auto& scenario : suite.scenarios)
    for (const auto& solver : suite.solvers)
      for (std::size_t b = 0; b < suite.budgets.size(); ++b) {
        const auto it = grouped.find({scenario.name, solver.label, static_cast<std::int64_t>(b)});
        if (it == grouped.end()) continue;
        const auto& group = it->second;
        GroupStats g;
        g.scenario = scenario.name;
        g.solver = solver.label;
        g.budget = b;
        g.runs = group.size();
        std::vector<double> fitness, evaluations, seconds;
        for (const auto& r : group) {
          g.feasible += r.feasible;
          g.certified += r.certified;
          g.errors += !r.error.empty();
          fitness.push_back(r.feasible ? r.fitness : 0.0);
          evaluations.push_back(static_cast<double>(r.evaluations));
          seconds.push_back(r.wall_seconds);
        }
        g.best = *std::min_element(fitness.begin(), fitness.end());
        g.worst = *std::max_element(fitness.begin(), fitness.end());
        g.q1 = quantile(fitness, 0.25);
        g.median = quantile(fitness, 0.5);
        g.q3 = quantile(fitness, 0.75);
        g.median_evaluations = quantile(evaluations, 0.5);
        g.median_seconds = quantile(seconds, 0.5);
        const std::int64_t cap = suite.budgets[b].max_evaluations;
        for (std::int64_t c : suite.checkpoints) {
          if (cap > 0 && c > cap) continue;
          std::vector<double> at;
          for (const auto& r : group) at.push_back(best_at(r, c));
          g.fixed_budget.emplace_back(c, quantile(at, 0.5));
        }
        summarize_fronts(group, g);
        const double f_star = best_known[scenario.name];
        if (f_star < 0.0)
          for (double delta : suite.targets)
            g.fixed_target.push_back(expected_running_time(group, f_star * (1.0 - delta)));
        report.groups.push_back(std::move(g));
      }
  // Ranks per (scenario, budget), averaged per solver.
  std::map<std::string, std::vector<double>> rank_sum, ert_rank_sum;
  const std::size_t middle = suite.targets.size() / 2;
  for (const auto& scenario : suite.scenarios)
    for (std::size_t b = 0; b < suite.budgets.size(); ++b) {
      std::vector<const GroupStats*> row;
      for (const auto& g : report.groups)
        if (g.scenario == scenario.name && g.budget == b) row.push_back(&g);
      if (row.size() < 2) continue;
      std::vector<double> medians, erts;
      for (const auto* g : row) {
        medians.push_back(g->median);
        erts.push_back(g->fixed_target.size() > middle ? g->fixed_target[middle].ert_evaluations : kInf);
      }
      const auto r1 = ranks(medians), r2 = ranks(erts);
      for (std::size_t i = 0; i < row.size(); ++i) {
        rank_sum[row[i]->solver].push_back(r1[i]);
        ert_rank_sum[row[i]->solver].push_back(r2[i]);
      }
    }
  for (const auto& solver : suite.solvers) {
    const auto& r = rank_sum[solver.label];
    const auto& e = ert_rank_sum[solver.label];
    if (!r.empty())
      report.mean_rank.emplace_back(solver.label,
                                    std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size()));
    if (!e.empty())
      report.mean_ert_rank.emplace_back(solver.label,
                                        std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(e.size()));
  }
  return report;
}

void write_report(const Suite& suite, const std::vector<RunRecord>& runs, const Report& report,
                  const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir / "ompl");
  // summary.csv
  std::ostringstream csv;
  csv << "scenario,solver,budget,runs,feasible,certified,errors,success_rate,certified_rate,best,q1,median,q3,worst,"
         "median_evaluations,median_seconds";
  for (std::int64_t c : suite.checkpoints) csv << ",best_at_" << c;
  for (double t : suite.targets) csv << ",ert_evals_" << t << ",ert_seconds_" << t << ",successes_" << t;
  csv << ",fronts,hypervolume_best,hypervolume_q1,hypervolume_median,hypervolume_q3,hypervolume_worst,"
         "hypervolume_reference_f_theta,hypervolume_reference_f_c,median_front_size,median_front_best,"
         "median_front_best_certified";
  csv << "\n";
  for (const auto& g : report.groups) {
    csv << g.scenario << "," << g.solver << "," << suite.budgets[g.budget].label() << "," << g.runs << "," << g.feasible
        << "," << g.certified << "," << g.errors << ","
        << csv_number(static_cast<double>(g.feasible) / static_cast<double>(g.runs)) << ","
        << csv_number(static_cast<double>(g.certified) / static_cast<double>(g.runs)) << "," << csv_number(g.best)
        << "," << csv_number(g.q1) << "," << csv_number(g.median) << "," << csv_number(g.q3) << ","
        << csv_number(g.worst) << "," << csv_number(g.median_evaluations) << "," << csv_number(g.median_seconds);
    for (std::int64_t c : suite.checkpoints) {
      const auto it =
          std::find_if(g.fixed_budget.begin(), g.fixed_budget.end(), [&](const auto& p) { return p.first == c; });
      csv << "," << (it == g.fixed_budget.end() ? "" : csv_number(it->second));
    }
    for (std::size_t i = 0; i < suite.targets.size(); ++i) {
      if (i < g.fixed_target.size())
        csv << "," << csv_number(g.fixed_target[i].ert_evaluations) << "," << csv_number(g.fixed_target[i].ert_seconds)
            << "," << g.fixed_target[i].successes;
      else
        csv << ",,,";
    }
    if (g.fronts > 0)
      csv << "," << g.fronts << "," << csv_number(g.hv_best) << "," << csv_number(g.hv_q1) << ","
          << csv_number(g.hv_median) << "," << csv_number(g.hv_q3) << "," << csv_number(g.hv_worst)
          << ","
          // "f_theta,f_c" as two columns; both empty when the runs' references differ
          << (g.hv_reference.find(',') != std::string::npos ? g.hv_reference : std::string(",")) << ","
          << csv_number(g.median_front_size) << "," << csv_number(g.median_front_best) << ","
          << csv_number(g.median_front_best_certified);
    else
      csv << ",0,,,,,,,,,,";
    csv << "\n";
  }
  write_file(out_dir / "summary.csv", csv.str());

  // summary.md
  std::ostringstream md;
  md << "# Bench: " << suite.name << "\n\n"
     << runs.size() << " runs of " << enumerate_runs(suite).size() << " (suite hash " << suite.hash
     << "). Fitness F is the paper's"
     << " eq. (13), minimized; an infeasible run counts as F = 0. Targets are the best-known value times (1 - "
        "gap).\n\n";
  // scripts/bench_stats.py replaces this block with the significance tests and intervals.
  md << "<!-- bench_stats:begin -->\n*Significance tests, confidence intervals and the critical-difference diagram are "
        "not"
        " computed for this folder yet: they need python3 with SciPy (see docs/bench.md); then run `sextic bench "
        "summarize"
        " DIR`.*\n<!-- bench_stats:end -->\n\n";
  md << "## Aggregate ranks\n\nMean rank over scenarios and budgets (1 = best), by median final F and by ERT to the "
     << (suite.targets.empty() ? 0.0 : suite.targets[suite.targets.size() / 2]) << " gap target.\n\n"
     << "| solver | mean rank (median F) | mean rank (ERT) |\n|---|---|---|\n";
  for (std::size_t i = 0; i < report.mean_rank.size(); ++i)
    md << "| " << report.mean_rank[i].first << " | " << fmt(report.mean_rank[i].second, 2) << " | "
       << (i < report.mean_ert_rank.size() ? fmt(report.mean_ert_rank[i].second, 2) : "-") << " |\n";
  for (const auto& [scenario, f_star] : report.best_known) {
    md << "\n## " << scenario << "\n\nBest known F = " << fmt(f_star) << "\n\n";
    // What `certified` means here, in the words of plan and result.json (issue 28): against the
    // scenario's own checker, which for the superquadric is not the true box.
    for (const Scenario& s : suite.scenarios)
      if (s.name == scenario) {
        const TrajectoryProblem problem(s);
        md << "Certified: free of contact over [0, T] against "
           << certified_against(problem.checker().name(), problem.checker().measure()) << " (tolerance "
           << fmt(s.certify_tolerance) << " mm).\n\n";
        break;
      }
    md << "| solver | budget | feasible | certified | best | Q1 | median | Q3 | worst | evals (median) | time (median)";
    for (double t : suite.targets) md << " | ERT evals, gap " << t;
    md << " |\n|---|---|---|---|---|---|---|---|---|---|---";
    for (std::size_t i = 0; i < suite.targets.size(); ++i) md << "|---";
    md << "|\n";
    for (const auto& g : report.groups) {
      if (g.scenario != scenario) continue;
      md << "| " << g.solver << " | " << suite.budgets[g.budget].label() << " | " << g.feasible << "/" << g.runs
         << " | " << g.certified << "/" << g.runs << " | " << fmt(g.best) << " | " << fmt(g.q1) << " | "
         << fmt(g.median) << " | " << fmt(g.q3) << " | " << fmt(g.worst) << " | " << fmt(g.median_evaluations, 0)
         << " | " << fmt(1000 * g.median_seconds, 1) << " ms";
      for (std::size_t i = 0; i < suite.targets.size(); ++i) {
        if (i >= g.fixed_target.size())
          md << " | -";
        else
          md << " | "
             << (g.fixed_target[i].successes ? fmt(g.fixed_target[i].ert_evaluations, 0) : std::string("never")) << " ("
             << g.fixed_target[i].successes << "/" << g.runs << ")";
      }
      md << " |\n";
    }
    bool fronts = false;
    for (const auto& g : report.groups) {
      if (g.scenario != scenario || g.fronts == 0) continue;
      if (!fronts)
        md << "\nMulti-objective runs, over (f_theta, f_c): the front's hypervolume (higher is better; a failed run "
              "counts as"
              " 0) against the reference point (f_theta rad, f_c mm), the front's size, its best F and its best "
              "certified F"
              " (0 when no point is certified), medians over the runs:\n\n"
              "| solver | budget | fronts | hypervolume: best | Q1 | median | Q3 | worst | reference | front size |"
              " best F on the front | best certified F |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      fronts = true;
      md << "| " << g.solver << " | " << suite.budgets[g.budget].label() << " | " << g.fronts << "/" << g.runs << " | "
         << fmt(g.hv_best, 2) << " | " << fmt(g.hv_q1, 2) << " | " << fmt(g.hv_median, 2) << " | " << fmt(g.hv_q3, 2)
         << " | " << fmt(g.hv_worst, 2) << " | " << reference_text(g.hv_reference) << " | "
         << fmt(g.median_front_size, 1) << " | " << fmt(g.median_front_best) << " | "
         << (std::isnan(g.median_front_best_certified) ? std::string("not checked")
                                                       : fmt(g.median_front_best_certified))
         << " |\n";
    }
    bool header = false;
    for (const auto& g : report.groups) {
      if (g.scenario != scenario || g.fixed_budget.empty()) continue;
      if (!header) {
        md << "\nMedian best F after N evaluations:\n\n| solver | budget";
        for (const auto& [c, v] : g.fixed_budget) md << " | " << c;
        md << " |\n|---|---";
        for (std::size_t i = 0; i < g.fixed_budget.size(); ++i) md << "|---";
        md << "|\n";
        header = true;
      }
      md << "| " << g.solver << " | " << suite.budgets[g.budget].label();
      for (const auto& [c, v] : g.fixed_budget) md << " | " << fmt(v);
      md << " |\n";
    }
  }
  write_file(out_dir / "summary.md", md.str());

  // OMPL benchmark logs, one experiment per scenario, one "planner" per solver and budget.
  char host[256] = "localhost";
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  for (const auto& scenario : suite.scenarios) {
    std::ostringstream log;
    double total = 0.0;
    for (const auto& r : runs)
      if (r.scenario == scenario.name) total += r.wall_seconds;
    std::size_t planners = 0;
    std::ostringstream body;
    for (const auto& solver : suite.solvers)
      for (std::size_t b = 0; b < suite.budgets.size(); ++b) {
        std::vector<const RunRecord*> group;
        for (const auto& r : runs)
          if (r.scenario == scenario.name && r.solver == solver.label && r.budget == static_cast<std::int64_t>(b))
            group.push_back(&r);
        if (group.empty()) continue;
        std::sort(group.begin(), group.end(),
                  [](const auto* a, const auto* c) { return a->seed_index < c->seed_index; });
        ++planners;
        body << solver.label << (suite.budgets.size() > 1 ? "_b" + std::to_string(b) : "") << "\n"
             << "2 common properties\n"
             << "optimizer VARCHAR(128) = " << solver.optimizer << "\n"
             << "max_evaluations INTEGER = " << suite.budgets[b].max_evaluations << "\n"
             << "8 properties for each run\ntime REAL\nsolved BOOLEAN\nfitness REAL\nevaluations INTEGER\n"
                "f_theta REAL\nf_c REAL\ncertified BOOLEAN\nseed_index INTEGER\n"
             << group.size() << " runs\n";
        for (const auto* r : group)
          body << csv_number(r->wall_seconds) << "; " << (r->feasible ? 1 : 0) << "; " << csv_number(r->fitness) << "; "
               << r->evaluations << "; " << csv_number(r->f_theta) << "; " << csv_number(r->f_c) << "; "
               << (r->certified ? 1 : 0) << "; " << r->seed_index << "; \n";
        body << "3 progress properties for each run\ntime REAL\nevaluations INTEGER\nbest_fitness REAL\n"
             << group.size() << " runs\n";
        for (const auto* r : group) {
          for (const auto& h : r->history)
            body << csv_number(h.seconds) << "," << h.evaluations << "," << csv_number(h.best_fitness) << ",;";
          body << "\n";
        }
        body << ".\n";
      }
    log << "Sextic version 0.1.0\nExperiment " << scenario.name << "\nRunning on " << host << "\nStarting at " << date
        << "\n<<<|\nsuite " << suite.name << " (hash " << suite.hash << "), scenario " << scenario.name << "\n|>>>\n"
        << suite.seed << " is the random seed\n"
        << suite.budgets.front().max_seconds << " seconds per run\n0 MB per run\n"
        << suite.seeds << " runs per planner\n"
        << csv_number(total) << " seconds spent to collect the data\n0 enum types\n"
        << planners << " planners\n"
        << body.str();
    write_file(out_dir / "ompl" / (scenario.name + ".log"), log.str());
  }
}

}  // namespace sextic::bench
