#include <cmath>
#include <map>
#include <stdexcept>

#include "common.hpp"

namespace sextic::python {

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(value.get<double>());
    case nlohmann::json::value_t::string: return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& item : value) out.append(to_python(item));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : value.items()) out[py::str(key)] = to_python(item);
      return out;
    }
    default: return py::none();
  }
}

nlohmann::json to_json_value(py::handle value) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) out[py::str(key).cast<std::string>()] = to_json_value(item);
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : value) out.push_back(to_json_value(item));
    return out;
  }
  // NumPy arrays and scalars, by their Python equivalents.
  if (py::hasattr(value, "tolist")) return to_json_value(value.attr("tolist")());
  if (py::hasattr(value, "__fspath__")) return value.attr("__fspath__")().cast<std::string>();
  throw py::type_error("cannot use a value of type " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                       " in a scenario or an option");
}

std::span<const double> as_vector(const DoubleArray& array, std::size_t expected, const char* what) {
  if (array.ndim() != 1 || static_cast<std::size_t>(array.shape(0)) != expected)
    throw py::value_error(std::string(what) + ": expected a vector of " + std::to_string(expected) +
                          " values (one per joint)");
  return {array.data(), expected};
}

py::array_t<double> to_array(std::span<const double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

std::string option_text(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::hasattr(value, "item")) return option_text(value.attr("item")());  // NumPy scalars
  throw py::type_error("an option's value must be a bool, an int, a float or a str");
}

RawOptions raw_options(const py::object& options) {
  RawOptions out;
  if (options.is_none()) return out;
  for (const auto& [key, value] : options.cast<py::dict>())
    out[py::str(key).cast<std::string>()] = RawOption{option_text(value), SourceLocation{}};
  return out;
}

py::object to_python(const OptionValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

py::list describe_options(const std::vector<OptionSpec>& specs) {
  py::list out;
  for (const auto& spec : specs) {
    py::dict d;
    d["name"] = spec.name;
    d["type"] = to_string(spec.type);
    d["default"] = to_python(spec.default_value);
    d["description"] = spec.description;
    if (!spec.choices.empty()) d["choices"] = spec.choices;
    if (spec.type == OptionType::integer || spec.type == OptionType::real) {
      d["minimum"] = spec.minimum;
      d["maximum"] = spec.maximum;
    }
    out.append(d);
  }
  return out;
}

std::size_t thread_count(std::int64_t threads) {
  if (threads < 0 || threads > static_cast<std::int64_t>(ThreadPool::kMaxThreads))
    throw py::value_error("threads: expected 0 (one per core) or a count from 1 to " +
                          std::to_string(ThreadPool::kMaxThreads) + ", got " + std::to_string(threads));
  return static_cast<std::size_t>(threads);
}

// ---- pools ----

struct PoolLease::Slot {
  std::mutex mutex;
  std::unique_ptr<ThreadPool> pool;
};

namespace {
std::mutex g_slots_mutex;
// Never destroyed: worker threads are not joined at exit, when the interpreter may be gone.
std::map<std::size_t, PoolLease::Slot*>& slots() {
  static auto* map = new std::map<std::size_t, PoolLease::Slot*>;
  return *map;
}
}  // namespace

PoolLease::PoolLease(std::size_t threads) {
  if (threads == 0) threads = ThreadPool::hardware_threads();
  Slot* slot = nullptr;
  {
    std::lock_guard lock(g_slots_mutex);
    auto& s = slots()[threads];
    if (!s) s = new Slot;
    slot = s;
  }
  if (slot->mutex.try_lock()) {
    slot_ = slot;
    if (!slot->pool) slot->pool = std::make_unique<ThreadPool>(threads);
    pool_ = slot->pool.get();
  } else {
    own_ = std::make_unique<ThreadPool>(threads);
    pool_ = own_.get();
  }
}

PoolLease::~PoolLease() {
  if (slot_) slot_->mutex.unlock();
}

}  // namespace sextic::python
