// sextic.Problem: the trajectory problem, its primitives, its report and its forms.

#include <cmath>
#include <limits>

#include "cli_common.hpp"
#include "common.hpp"
#include "json_output.hpp"
#include "sextic/forms/constrained_form.hpp"
#include "sextic/forms/penalty_form.hpp"
#include "sextic/config/scenario_reader.hpp"

namespace sextic::python {
namespace {

ProblemHandle make_problem(Scenario scenario, const std::optional<std::string>& collision, std::string path) {
  if (collision) {  // as `sextic plan --collision`
    scenario.collision = *collision;
    scenario.collision_options.clear();
    scenario.collision_where = SourceLocation{};
  }
  return ProblemHandle{std::make_shared<const TrajectoryProblem>(std::move(scenario)), std::move(path)};
}

const TrajectoryProblem& get(const ProblemHandle& h) { return *h.problem; }

// The rows of an (N, n) array; ValueError otherwise.
std::size_t check_rows(const DoubleArray& points, std::size_t n, const char* what) {
  if (points.ndim() != 2 || static_cast<std::size_t>(points.shape(1)) != n)
    throw py::value_error(std::string(what) + ": expected an (N, " + std::to_string(n) + ") array, one point per row");
  return static_cast<std::size_t>(points.shape(0));
}

// Every value of a (count, n) array finite; ValueError naming the first that is not, by row and column.
void check_finite_rows(const double* x, std::size_t count, std::size_t n, const char* what) {
  for (std::size_t i = 0; i < count * n; ++i)
    if (!std::isfinite(x[i]))
      throw py::value_error(std::string(what) + "[" + std::to_string(i / n) + ", " + std::to_string(i % n) +
                            "]: not a finite number (" + py::repr(py::float_(x[i])).cast<std::string>() + ")");
}

py::array_t<double> matrix(std::size_t rows, std::size_t cols) {
  return py::array_t<double>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}

PenaltySettings penalty_settings_from(double weight, double margin, double limit_scale,
                                      const std::optional<std::vector<double>>& smoothing) {
  PenaltySettings s;
  s.weight = weight;
  s.margin = margin;
  s.limit_scale = limit_scale;
  if (smoothing) s.smoothing = *smoothing;
  return s;
}

}  // namespace

void bind_problem(py::module_& m) {
  py::class_<ProblemHandle>(m, "Problem", R"(The trajectory problem of one scenario (docs/problem.md).

The decision vector g holds one free coefficient G per joint. Load one with Problem.from_yaml(path),
Problem.from_dict(config) or Problem.paper(). Every method is thread-safe and releases the GIL
while C++ computes.)")
      .def_static(
          "from_yaml",
          [](const py::object& path, std::optional<std::string> collision) {
            const std::string p = py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
            return make_problem(load_scenario(p), collision, p);
          },
          py::arg("path"), py::arg("collision") = py::none(),
          "Loads a scenario file (docs/config.md); `collision` replaces its checker as `sextic plan --collision` "
          "does. Raises sextic.InputError with the file, line, column and field of a bad value.")
      .def_static(
          "from_dict",
          [](const py::object& config, std::optional<std::string> collision) {
            if (!py::isinstance<py::dict>(config))
              throw py::type_error("from_dict expects a dict with the config's schema");
            // JSON is YAML: the dict goes through the same reader as a file.
            const std::string text = to_json_value(config).dump(1);
            return make_problem(parse_scenario(text, kDictSource), collision, "");
          },
          py::arg("config"), py::arg("collision") = py::none(),
          "A scenario from a dict with the config file's schema (numbers or expression strings such as 'pi/2'). "
          "Raises sextic.InputError naming the field of a bad value.")
      .def_static(
          "paper", [](std::optional<std::string> collision) { return make_problem(paper_scenario(), collision, ""); },
          py::arg("collision") = py::none(), "The paper's scenario (configs/paper.yaml, compiled in).")

      .def_property_readonly("name", [](const ProblemHandle& h) { return get(h).scenario().name; })
      .def_property_readonly("config_path",
                             [](const ProblemHandle& h) -> py::object {
                               if (h.config_path.empty()) return py::none();
                               return py::str(h.config_path);
                             })
      .def_property_readonly("dimension", [](const ProblemHandle& h) { return get(h).dimension(); })
      .def_property_readonly(
          "lower", [](const ProblemHandle& h) { return to_array(get(h).lower()); }, "Lower bounds of g.")
      .def_property_readonly(
          "upper", [](const ProblemHandle& h) { return to_array(get(h).upper()); }, "Upper bounds of g.")
      .def_property_readonly(
          "bounds",
          [](const ProblemHandle& h) {
            py::list out;
            for (std::size_t j = 0; j < get(h).dimension(); ++j)
              out.append(py::make_tuple(get(h).lower()[j], get(h).upper()[j]));
            return out;
          },
          "[(lower, upper)] per joint, as scipy.optimize takes them.")
      .def_property_readonly(
          "sample_times", [](const ProblemHandle& h) { return to_array(get(h).sample_times()); },
          "The time samples (s) at which collisions and path metrics are evaluated.")
      .def_property_readonly("duration", [](const ProblemHandle& h) { return get(h).scenario().duration; })
      .def_property_readonly("checker", [](const ProblemHandle& h) { return std::string(get(h).checker().name()); })
      .def_property_readonly(
          "optimizer", [](const ProblemHandle& h) { return get(h).scenario().optimizer.name; },
          "The optimizer the scenario names (sextic.plan's default).")
      .def_property_readonly("best_known",
                             [](const ProblemHandle& h) -> py::object {
                               const auto& best = get(h).scenario().best_known;
                               if (!best) return py::none();
                               return py::float_(*best);
                             })
      .def_property_readonly("constraint_count", [](const ProblemHandle& h) { return get(h).constraint_count(); })
      .def_property_readonly(
          "evaluation_count", [](const ProblemHandle& h) { return get(h).evaluation_count(); },
          "Evaluations of any kind of this problem so far.")
      .def_property_readonly(
          "scenario", [](const ProblemHandle& h) { return to_python(cli::to_json(get(h).scenario())); },
          "The scenario as result.json echoes it.")

      .def(
          "fitness",
          [](const ProblemHandle& h, const DoubleArray& g) {
            const auto x = as_vector(g, get(h).dimension(), "g");
            py::gil_scoped_release release;
            return get(h).fitness(x);
          },
          py::arg("g"), "The paper's fitness, eq. (13), minimized: negative for feasible g, 0 for infeasible.")
      .def(
          "fitness_batch",
          [](const ProblemHandle& h, const DoubleArray& points, std::int64_t threads) {
            const std::size_t n = get(h).dimension();
            const std::size_t count = check_rows(points, n, "points");
            const std::size_t pool_threads = thread_count(threads);
            const double* x = points.data();
            check_finite_rows(x, count, n, "points");
            py::array_t<double> out(static_cast<py::ssize_t>(count));
            double* f = out.mutable_data();
            {
              py::gil_scoped_release release;
              PoolLease lease(pool_threads);
              const TrajectoryProblem& problem = get(h);
              lease.pool().parallel_for(count, [&](std::size_t i) { f[i] = problem.fitness({x + i * n, n}); });
            }
            return out;
          },
          py::arg("points"), py::arg("threads") = 0,
          "The fitness of every row of an (N, n) array, on `threads` threads (0: all cores), without the GIL.")
      .def(
          "cost",
          [](const ProblemHandle& h, const DoubleArray& g) {
            const auto x = as_vector(g, get(h).dimension(), "g");
            py::gil_scoped_release release;
            return get(h).cost(x);
          },
          py::arg("g"), "n1 f_theta + n2 f_c, the objective without its constraints.")
      .def(
          "constraints",
          [](const ProblemHandle& h, const DoubleArray& g) {
            const auto x = as_vector(g, get(h).dimension(), "g");
            py::array_t<double> c(static_cast<py::ssize_t>(get(h).constraint_count()));
            std::span<double> cs(c.mutable_data(), get(h).constraint_count());
            py::gil_scoped_release release;
            get(h).constraints(x, cs, {}, nullptr);
            return c;
          },
          py::arg("g"),
          "The constraint vector, c <= 0 feasible: c[0] = -(smallest clearance, mm), then max|qd_j|/limit - 1, "
          "then max|qdd_j|/limit - 1.")
      .def(
          "feasible",
          [](const ProblemHandle& h, const DoubleArray& g) {
            const auto x = as_vector(g, get(h).dimension(), "g");
            py::gil_scoped_release release;
            return get(h).feasible(x);
          },
          py::arg("g"))
      .def(
          "evaluate",
          [](const ProblemHandle& h, const DoubleArray& g) {
            const auto x = as_vector(g, get(h).dimension(), "g");
            Evaluation e;
            {
              py::gil_scoped_release release;
              e = get(h).evaluate(x);
            }
            return to_python(cli::to_json(e, get(h).scenario()));
          },
          py::arg("g"), "Every metric of g, as a dict with result.json's `evaluation` fields.")
      .def(
          "trajectory",
          [](const ProblemHandle& h, const DoubleArray& g, const std::optional<DoubleArray>& times) {
            const std::size_t n = get(h).joints();
            const auto x = as_vector(g, get(h).dimension(), "g");
            const DoubleArray t = times ? *times : DoubleArray(to_array(get(h).sample_times(x)));
            if (t.ndim() != 1) throw py::value_error("times: expected a 1-D array");
            const std::size_t count = static_cast<std::size_t>(t.shape(0));
            const Trajectory trajectory = get(h).trajectory(x);
            // The family is defined on [0, T] only: a polynomial evaluated beyond it is no motion
            // of the problem's (1e41 rad at t = 1000 s on the paper's).
            const double duration = trajectory.duration();
            for (std::size_t i = 0; i < count; ++i)
              if (!(t.data()[i] >= 0.0 && t.data()[i] <= duration))
                throw py::value_error("times[" + std::to_string(i) + "]: " + py::repr(py::float_(t.data()[i])).cast<std::string>() +
                                      " s is outside the motion [0, T], T = " + py::repr(py::float_(duration)).cast<std::string>() + " s");
            auto q = matrix(count, n), qd = matrix(count, n), qdd = matrix(count, n);
            for (std::size_t i = 0; i < count; ++i) {
              trajectory.positions(t.data()[i], {q.mutable_data() + i * n, n});
              trajectory.velocities(t.data()[i], {qd.mutable_data() + i * n, n});
              trajectory.accelerations(t.data()[i], {qdd.mutable_data() + i * n, n});
            }
            return py::make_tuple(q, qd, qdd);
          },
          py::arg("g"), py::arg("times") = py::none(),
          "Joint positions, velocities and accelerations, each (len(times), n), at `times` (default: the "
          "sample times).")
      .def(
          "end_effector",
          [](const ProblemHandle& h, const DoubleArray& q) -> py::object {
            const Robot& robot = get(h).scenario().robot;
            const std::size_t n = robot.dof();  // joint angles, not the decision vector
            auto tip = [&](const double* row, double* out) {
              const Vec3 p = robot.end_effector({row, n});
              out[0] = p.x(), out[1] = p.y(), out[2] = p.z();
            };
            if (q.ndim() == 1) {
              as_vector(q, n, "q");
              py::array_t<double> out(3);
              tip(q.data(), out.mutable_data());
              return out;
            }
            const std::size_t rows = check_rows(q, n, "q");
            auto out = matrix(rows, 3);
            for (std::size_t i = 0; i < rows; ++i) tip(q.data() + i * n, out.mutable_data() + 3 * i);
            return out;
          },
          py::arg("q"), "The end effector's position (mm) at joint angles q: (n,) -> (3,), (T, n) -> (T, 3).")
      .def(
          "arm_points",
          [](const ProblemHandle& h, const DoubleArray& q) {
            const Robot& robot = get(h).scenario().robot;
            const auto x = as_vector(q, robot.dof(), "q");
            std::vector<Vec3> points(robot.arm_point_count());
            robot.arm_points(x, points);
            auto out = matrix(points.size(), 3);
            for (std::size_t i = 0; i < points.size(); ++i)
              for (int k = 0; k < 3; ++k) out.mutable_data()[3 * i + static_cast<std::size_t>(k)] = points[i][k];
            return out;
          },
          py::arg("q"),
          "The arm's points (mm) at joint angles q: the polyline (base to end effector), then, for a robot with "
          "capsules, their ends and the spheres' centres.")
      .def(
          "fk",
          [](const ProblemHandle& h, const DoubleArray& q) {
            // As `sextic fk CONFIG --q ... --json`: the tool point, every moving joint's frame and
            // every link's pose (origin mm, rotation 3x3), in the base frame.
            const Robot& robot = get(h).scenario().robot;
            const std::size_t n = robot.dof();
            const auto x = as_vector(q, n, "q");
            std::vector<Rigid> frames(n);
            robot.forward_kinematics(x, frames);
            auto point = [](const Vec3& v) {
              py::array_t<double> out(3);
              for (int k = 0; k < 3; ++k) out.mutable_data()[k] = v[k];
              return out;
            };
            auto rotation = [](const Mat3& r) {
              auto out = matrix(3, 3);
              for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 3; ++k) out.mutable_data()[3 * i + k] = r(i, k);
              return out;
            };
            py::list frame_list, link_list;
            for (const Rigid& f : frames)
              frame_list.append(py::dict(py::arg("origin") = point(f.translation), py::arg("rotation") = rotation(f.rotation)));
            for (std::size_t i = 0; i < robot.links().size(); ++i) {
              const Rigid pose = robot.link_pose(frames, i);
              link_list.append(py::dict(py::arg("name") = robot.links()[i].name, py::arg("frame") = robot.links()[i].frame,
                                        py::arg("origin") = point(pose.translation),
                                        py::arg("rotation") = rotation(pose.rotation)));
            }
            return py::dict(py::arg("tool") = point(robot.end_effector(x)), py::arg("frames") = frame_list,
                            py::arg("links") = link_list);
          },
          py::arg("q"),
          "Forward kinematics at joint angles q (n,), as `sextic fk --json`: {'tool': (3,) mm, 'frames': [{'origin', "
          "'rotation'}] per moving joint, 'links': [{'name', 'frame', 'origin', 'rotation'}]}, in the base frame.")

      // The forms, each through an Objective of its own (uncounted by any run); inside a solver use
      // the objective's methods, which count.
      .def(
          "constrained",
          [](const ProblemHandle& h, const DoubleArray& g) {
            const auto x = as_vector(g, get(h).dimension(), "g");
            py::array_t<double> c(static_cast<py::ssize_t>(get(h).constraint_count()));
            double cost = 0.0;
            {
              py::gil_scoped_release release;
              ThreadPool pool(1);
              Objective objective(get(h), Budget{}, pool);
              ConstrainedForm form(objective);
              cost = form.evaluate(x, {c.mutable_data(), form.constraint_count()});
            }
            return py::make_tuple(cost, c);
          },
          py::arg("g"), "The constrained form: (cost, c) with c <= 0 feasible (the constraints method's vector).")
      .def(
          "penalty",
          [](const ProblemHandle& h, const DoubleArray& g, double weight, double margin, double limit_scale,
             const std::optional<std::vector<double>>& smoothing, bool gradient) -> py::object {
            const std::size_t n = get(h).dimension();
            const auto x = as_vector(g, n, "g");
            py::array_t<double> grad(static_cast<py::ssize_t>(gradient ? n : 0));
            double value = 0.0;
            {
              py::gil_scoped_release release;
              ThreadPool pool(1);
              Objective objective(get(h), Budget{}, pool);
              PenaltyForm form(objective, penalty_settings_from(weight, margin, limit_scale, smoothing));
              value = form.value(x, {grad.mutable_data(), gradient ? n : 0});
            }
            if (!gradient) return py::float_(value);
            return py::make_tuple(value, grad);
          },
          py::arg("g"), py::arg("weight") = 1.0, py::arg("margin") = 1.0, py::arg("limit_scale") = 100.0,
          py::arg("smoothing") = py::none(), py::arg("gradient") = true,
          "The smoothed penalty form (docs/optimizers.md) and its exact gradient: (value, gradient), or the value "
          "alone with gradient=False.")
      .def("__repr__", [](const ProblemHandle& h) {
        return "<sextic.Problem '" + get(h).scenario().name + "': " + std::to_string(get(h).dimension()) + " joints, " +
               std::to_string(get(h).scenario().obstacles.size()) + " obstacles, checker " +
               std::string(get(h).checker().name()) + ">";
      });
}

}  // namespace sextic::python
