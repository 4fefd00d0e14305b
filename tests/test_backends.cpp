#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "sextic/optimizers/nlopt_optimizer.hpp"
#include "sextic/optimizers/optimizer.hpp"
#include "paper_fixtures.hpp"

using namespace sextic;
using sextic_test::run_sextic;

namespace {
using sextic_test::kPaper;

nlohmann::json plan(const std::string& args) {
  const auto dir = sextic_test::temp_dir("backend");
  const auto r = run_sextic("plan " + kPaper + " " + args + " --json --out " + dir.string());
  std::filesystem::remove_all(dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}
}  // namespace

TEST_CASE("every back end returns a feasible trajectory for the paper scenario from sextic plan") {
  for (const std::string args :
       {"--optimizer ga", "--optimizer crs2 --max-evaluations 2000", "--optimizer isres --max-evaluations 2000",
        "--optimizer ipopt", "--optimizer ipopt -o formulation=constraints",
        "--optimizer nlopt -o algorithm=LN_COBYLA --max-evaluations 2000",
        // SLSQP's first step fails at the quintic with penalty weight 1 (docs/optimizers.md).
        "--optimizer nlopt -o algorithm=LD_SLSQP -o penalty=1e-3 --max-evaluations 2000",
        "--optimizer nlopt -o algorithm=G_MLSL_LDS -o local_algorithm=LN_COBYLA --max-evaluations 3000"}) {
    INFO(args);
    const auto j = plan(args);
    CHECK(j["feasible"] == true);
    CHECK(j["fitness"].get<double>() < -0.085);  // better than the paper's -0.0853
    CHECK(j["evaluations"].get<int>() <= 3100);
    CHECK_FALSE(j["stop_reason"].get<std::string>().empty());
  }
}

TEST_CASE("NLopt and Ipopt runs are reproducible from their seed") {
  for (const std::string args : {"--optimizer crs2 --max-evaluations 800", "--optimizer isres --max-evaluations 800",
                                 "--optimizer ipopt -o start=random -o starts=2"}) {
    INFO(args);
    const auto a = plan(args + " --seed 4 --threads 1");
    const auto b = plan(args + " --seed 4 --threads 2");
    CHECK(a["params"] == b["params"]);
    CHECK(a["evaluations"] == b["evaluations"]);
  }
  CHECK(plan("--optimizer crs2 --max-evaluations 800 --seed 4")["params"] !=
        plan("--optimizer crs2 --max-evaluations 800 --seed 5")["params"]);
}

TEST_CASE("the form follows the algorithm, and unsuited algorithms are clear errors") {
  CHECK(nlopt_form("GN_CRS2_LM", "", "auto") == ProblemForm::fitness);
  CHECK(nlopt_form("GN_ISRES", "", "auto") == ProblemForm::constrained);
  CHECK(nlopt_form("LN_COBYLA", "", "auto") == ProblemForm::constrained);
  CHECK(nlopt_form("LD_SLSQP", "", "auto") == ProblemForm::penalty);
  CHECK(nlopt_form("G_MLSL_LDS", "LD_LBFGS", "auto") == ProblemForm::penalty);
  CHECK(nlopt_form("AUGLAG", "LN_COBYLA", "auto") == ProblemForm::constrained);
  CHECK(nlopt_form("GN_CRS2_LM", "", "penalty") == ProblemForm::penalty);

  const auto unknown = run_sextic("plan " + kPaper + " --optimizer nlopt -o algorithm=GN_CRS3 --out /tmp/x_sextic");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err,
             Catch::Contains(
                 "--option: optimizer.options.algorithm: unknown NLopt algorithm 'GN_CRS3'; NLopt's are: GN_DIRECT") &&
                 Catch::Contains("GN_ISRES") && Catch::Contains("LD_SLSQP"));
  const auto unsuited = run_sextic(
      "plan " + kPaper + " --optimizer nlopt -o algorithm=GN_CRS2_LM -o form=constrained --out /tmp/x_sextic");
  CHECK(unsuited.exit_code == 2);
  CHECK_THAT(unsuited.err, Catch::Contains("GN_CRS2_LM cannot take the constrained form") &&
                               Catch::Contains("algorithms that can: GN_ORIG_DIRECT") && Catch::Contains("GN_ISRES"));
  const auto needs_gradient =
      run_sextic("plan " + kPaper + " --optimizer nlopt -o algorithm=LD_MMA -o form=fitness --out /tmp/x_sextic");
  CHECK(needs_gradient.exit_code == 2);
  CHECK_THAT(needs_gradient.err, Catch::Contains("LD_MMA needs gradients"));
  const auto no_local = run_sextic("plan " + kPaper + " --optimizer nlopt -o algorithm=G_MLSL --out /tmp/x_sextic");
  CHECK(no_local.exit_code == 2);
  CHECK_THAT(no_local.err, Catch::Contains("G_MLSL needs a local algorithm"));
  const auto no_bounds = run_sextic("plan " + kPaper + " --optimizer nlopt -o algorithm=LN_NEWUOA --out /tmp/x_sextic");
  CHECK(no_bounds.exit_code == 2);
  CHECK_THAT(no_bounds.err, Catch::Contains("LN_NEWUOA ignores bounds"));
  const auto bad_ipopt =
      run_sextic("plan " + kPaper + " --optimizer ipopt -o ipopt.no_such_option=1 --out /tmp/x_sextic");
  CHECK(bad_ipopt.exit_code == 2);
  CHECK(bad_ipopt.err ==
        "sextic: --option: optimizer.options.ipopt.no_such_option: Ipopt does not accept this option "
        "or value '1' (see Ipopt's option list)\n");
  const auto bad_start =
      run_sextic("plan " + kPaper + " --optimizer ipopt -o start=given -o start_point=1,2 --out /tmp/x_sextic");
  CHECK(bad_start.exit_code == 2);
  CHECK(bad_start.err ==
        "sextic: --option: optimizer.options.start_point: expected 6 comma-separated values (one per "
        "decision variable, in the problem's order), got 2\n");
  std::filesystem::remove_all("/tmp/x_sextic");
}

TEST_CASE("Ipopt's derivative checker agrees with the analytic gradient") {
  const auto dir = sextic_test::temp_dir("ipopt_dt");
  const auto log = dir / "ipopt.txt";
  for (const std::string start : {"0.0211e-4,0,0.1111e-4,0,0.1031e-4,0", "0,11e-5,0,-9e-5,0,0", "0,0,0,0,0,0"}) {
    INFO(start);
    const auto r = run_sextic("plan " + kPaper + " --optimizer ipopt -o start=given -o start_point=" + start +
                              " -o max_iterations=0 -o max_rounds=1 -o margin=20 -o ipopt.derivative_test=first-order"
                              " -o ipopt.output_file=" +
                              log.string() + " -o ipopt.file_print_level=5 --force --out " + (dir / "out").string());
    REQUIRE(r.exit_code == 0);
    const std::string text = sextic_test::read_file(log);
    CHECK_THAT(text, Catch::Contains("Starting derivative checker for first derivatives."));
    CHECK_THAT(text, Catch::Contains("No errors detected by derivative checker."));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the budget caps NLopt and Ipopt, and the result is judged exactly") {
  const auto crs = plan("--optimizer crs2 --max-evaluations 300");
  CHECK(crs["evaluations"] == 300);
  CHECK(crs["stop_reason"] == "max_evaluations");
  const auto ipopt = plan("--optimizer ipopt --max-evaluations 25");
  CHECK(ipopt["evaluations"].get<int>() <= 26);
  // The exact evaluation is what is reported, whatever form was optimized.
  const auto e = ipopt["evaluation"];
  CHECK(ipopt["fitness"] == e["fitness"]);
  CHECK(e["feasible"] == (e["fitness"].get<double>() < 0.0));
}

TEST_CASE("crs2 and isres list and take only the options they use; typed settings keep the declared defaults") {
  const auto& registry = OptimizerRegistry::instance();
  auto names = [&](const std::string& optimizer) {
    std::vector<std::string> out;
    for (const auto& spec : registry.find(optimizer)->options) out.push_back(spec.name);
    return out;
  };
  CHECK(names("crs2") == std::vector<std::string>{"population", "max_evaluations", "xtol_rel", "ftol_rel"});
  CHECK(names("isres") ==
        std::vector<std::string>{"population", "max_evaluations", "xtol_rel", "ftol_rel", "constraint_tolerance"});
  // `nlopt` keeps every option, its own and the shared start and penalty groups, in that order.
  const auto all = names("nlopt");
  CHECK(all.front() == "algorithm");
  CHECK(std::find(all.begin(), all.end(), "start") != all.end());
  CHECK(std::find(all.begin(), all.end(), "smooth_length") != all.end());
  const auto list = run_sextic("list");
  REQUIRE(list.exit_code == 0);
  const std::string crs2 =
      list.out.substr(list.out.find("\n  crs2\n"), list.out.find("\n  isres\n") - list.out.find("\n  crs2\n"));
  CHECK_THAT(crs2, !Catch::Contains("start") && !Catch::Contains("penalty") && !Catch::Contains("local_algorithm"));
  // An option that does not apply is an error that lists the ones that do.
  const auto start = run_sextic("plan " + kPaper + " --optimizer crs2 -o start=random --out /tmp/x_sextic_crs2");
  CHECK(start.exit_code == 2);
  CHECK_THAT(start.err, Catch::Contains("optimizer.options.start") && Catch::Contains("population"));
  // The settings read from the declaration are the declared defaults.
  const NloptSettings defaults;
  const Options resolved = Options::resolve(NloptOptimizer::settings_table().specs(), {}, "optimizer.options");
  const NloptSettings read = NloptOptimizer::settings_table().read(resolved);
  CHECK(read.algorithm == defaults.algorithm);
  CHECK(read.max_evaluations == 2000);
  CHECK(read.constraint_tolerance == 1e-6);
}
