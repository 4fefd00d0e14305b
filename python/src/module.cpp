// The compiled part of the `sextic` Python package (python/sextic/ holds the rest): the problem,
// the solvers and the bench of the C++ library, with the GIL released wherever C++ computes.

#include "common.hpp"
#include "sextic/backends.hpp"
#include "sextic/collision/checker.hpp"

namespace sextic::python {
namespace {

// sextic.InputError (python/sextic/_errors.py), raised for every sextic::InputError.
void raise_input_error(const InputError& e) {
  // Leaked on purpose: a static py::object would be released after the interpreter is gone.
  static auto* cls = new py::object(py::module_::import("sextic._errors").attr("InputError"));
  SourceLocation where = e.where();
  if (where.file == kDictSource) where.line = where.column = 0;
  std::string text;
  if (!where.file.empty()) {
    text += where.file;
    if (where.line > 0) text += ":" + std::to_string(where.line);
    if (where.line > 0 && where.column > 0) text += ":" + std::to_string(where.column);
    text += ": ";
  }
  if (!e.field().empty()) text += e.field() + ": ";
  text += e.message();
  auto optional = [](bool known, py::object value) { return known ? value : py::none(); };
  py::object error =
      (*cls)(text, optional(!where.file.empty(), py::str(where.file)), optional(where.line > 0, py::int_(where.line)),
             optional(where.column > 0, py::int_(where.column)), optional(!e.field().empty(), py::str(e.field())),
             py::str(e.message()));
  PyErr_SetObject(cls->ptr(), error.ptr());
}

py::list registry_listing(const auto& entries) {
  py::list out;
  for (const auto& entry : entries) {
    py::dict d;
    d["name"] = entry.name;
    d["description"] = entry.description;
    d["options"] = describe_options(entry.options);
    out.append(d);
  }
  return out;
}

}  // namespace
}  // namespace sextic::python

PYBIND11_MODULE(_sextic, m) {
  using namespace sextic;
  using namespace sextic::python;
  m.doc() = "Compiled core of the sextic package; use `import sextic`.";
  register_backends();

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    }
  });

  m.attr("__version__") = SEXTIC_VERSION;
  m.def("built_backends", &built_backends, "The optional back ends this build has: any of nlopt, ipopt, fcl.");
  m.def(
      "optimizers",
      [] {
        py::list out = registry_listing(OptimizerRegistry::instance().entries());
        for (std::size_t i = 0; i < out.size(); ++i) {
          const auto& entry = OptimizerRegistry::instance().entries()[i];
          out[i]["serialized"] = entry.traits.serialized;
        }
        return out;
      },
      "Every registered optimizer: name, description and options (name, type, default, description, ...).");
  m.def(
      "checkers", [] { return registry_listing(CheckerRegistry::instance().entries()); },
      "Every registered collision checker: name, description and options.");

  bind_problem(m);
  bind_solvers(m);
  bind_bench(m);
  bind_benchmark(m);
}
