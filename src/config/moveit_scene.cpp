// MoveIt's .scene format, line by line:
//   scene name
//   * object name
//   [x y z            object pose, written by MoveIt 1.1 and later
//    qx qy qz qw]
//   number of shapes
//   per shape: type (box | sphere | cylinder), its dimensions (box: x y z sizes; sphere: radius;
//   cylinder: radius length), position x y z, orientation qx qy qz qw, optionally a colour r g b a
//   .                 the end
// A shape's pose is relative to its object's pose when the object has one.

#include "sextic/config/moveit_scene.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>

#include "sextic/support/error.hpp"
#include "config/input_file.hpp"

namespace sextic {
namespace {

constexpr double kMetre = 1000.0;

class SceneReader {
 public:
  SceneReader(std::string_view text, std::string source) : source_(std::move(source)) {
    std::string line;
    std::istringstream in{std::string(text)};
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }

  bool at_end() {
    skip_blank();
    return next_ >= lines_.size();
  }
  // The next non-blank line, trimmed.
  std::string line(const std::string& what) {
    skip_blank();
    if (next_ >= lines_.size()) fail(lines_.size() + 1, 1, what, "the file ends here; expected " + what);
    current_ = next_++;
    const std::string& l = lines_[current_];
    const auto begin = l.find_first_not_of(" \t");
    column_ = begin + 1;
    return l.substr(begin, l.find_last_not_of(" \t") - begin + 1);
  }
  // The next line as exactly `count` numbers.
  std::vector<double> numbers(std::size_t count, const std::string& what) {
    const std::string text = line(what);
    std::istringstream in(text);
    std::vector<double> values;
    std::string token;
    while (in >> token) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size() || !std::isfinite(v)) fail_here(what, "'" + token + "' is not a number");
      values.push_back(v);
    }
    if (values.size() != count)
      fail_here(what, "expected " + std::to_string(count) + " numbers, got " + std::to_string(values.size()));
    return values;
  }
  // How many numbers the next non-blank line holds (0 when it is not all numbers).
  std::size_t peek_count() {
    skip_blank();
    if (next_ >= lines_.size()) return 0;
    std::istringstream in(lines_[next_]);
    std::string token;
    std::size_t n = 0;
    while (in >> token) {
      std::size_t used = 0;
      try {
        std::stod(token, &used);
      } catch (const std::exception&) {
        return 0;
      }
      if (used != token.size()) return 0;
      ++n;
    }
    return n;
  }
  [[noreturn]] void fail_here(const std::string& field, const std::string& message) const {
    fail(current_ + 1, column_, field, message);
  }
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& field,
                         const std::string& message) const {
    throw InputError(SourceLocation{source_, static_cast<int>(line), static_cast<int>(column)}, field, message);
  }

 private:
  void skip_blank() {
    while (next_ < lines_.size() && lines_[next_].find_first_not_of(" \t") == std::string::npos) ++next_;
  }
  std::string source_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0, current_ = 0, column_ = 1;
};

struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 position = Vec3::Zero();  // mm
};

Pose read_pose(SceneReader& r, const std::string& field) {
  const auto p = r.numbers(3, field + ".position");
  const auto q = r.numbers(4, field + ".orientation");
  const Eigen::Quaterniond quaternion(q[3], q[0], q[1], q[2]);
  if (!(quaternion.norm() > 1e-9)) r.fail_here(field + ".orientation", "the quaternion is zero");
  return {quaternion.normalized().toRotationMatrix(), Vec3(p[0], p[1], p[2]) * kMetre};
}

double positive(SceneReader& r, double v, const std::string& field) {
  if (!(v > 0.0)) r.fail_here(field, "dimensions must be positive");
  return v * kMetre;
}

}  // namespace

std::vector<Obstacle> parse_moveit_scene(std::string_view text, const std::string& source) {
  SceneReader r(text, source);
  std::vector<Obstacle> obstacles;
  r.line("the scene name");
  while (!r.at_end()) {
    const std::string header = r.line("an object ('* name') or '.'");
    if (header == ".") {
      // One end marker, at the end of the file: objects written after it (a '.' after each object)
      // would be dropped without a word, so anything but blank lines there is an error.
      if (!r.at_end()) {
        r.line("the end of the file");
        r.fail_here("end", "the scene ended with '.' on an earlier line, but the file goes on; the format has "
                           "one '.', after the last object");
      }
      break;
    }
    if (header.rfind("*", 0) != 0) r.fail_here("object", "expected '* name' or '.', got '" + header + "'");
    std::string name = header.substr(1);
    name.erase(0, name.find_first_not_of(" \t"));
    const std::string field = "object '" + name + "'";
    Pose object;
    if (r.peek_count() == 3) object = read_pose(r, field);  // MoveIt 1.1+: the object's own pose
    const auto count = r.numbers(1, field + ".shapes");
    if (count[0] < 0 || count[0] != std::floor(count[0])) r.fail_here(field + ".shapes", "expected a shape count");
    // A shape takes at least four lines of a file of at most 16 MB: a larger count is not a scene.
    if (count[0] > 1e6) r.fail_here(field + ".shapes", "more than 1,000,000 shapes in one object");
    const auto shapes = static_cast<std::size_t>(count[0]);
    for (std::size_t s = 0; s < shapes; ++s) {
      const std::string shape_field = field + ".shape[" + std::to_string(s) + "]";
      const std::string type = r.line(shape_field + " type");
      // The next object or the end marker where a shape should be: the count is wrong, not the shape.
      if (type == "." || type.rfind("*", 0) == 0)
        r.fail_here(field + ".shapes", field + " says it has " + std::to_string(shapes) + " shape" +
                                           (shapes == 1 ? "" : "s") + ", but " +
                                           (type == "." ? "the scene ends" : "the next object begins") +
                                           " after " + std::to_string(s));
      Obstacle obstacle;
      std::vector<double> d;
      if (type == "box") {
        d = r.numbers(3, shape_field + ".dimensions");
        obstacle =
            Box{Vec3::Zero(),
                Vec3(positive(r, d[0], shape_field), positive(r, d[1], shape_field), positive(r, d[2], shape_field)),
                Mat3::Identity()};
      } else if (type == "sphere") {
        d = r.numbers(1, shape_field + ".dimensions");
        obstacle = Sphere{Vec3::Zero(), positive(r, d[0], shape_field)};
      } else if (type == "cylinder") {
        d = r.numbers(2, shape_field + ".dimensions");  // radius, length (MoveIt's order)
        obstacle =
            Cylinder{Vec3::Zero(), positive(r, d[0], shape_field), positive(r, d[1], shape_field), Mat3::Identity()};
      } else {
        r.fail_here(shape_field, "shape '" + type + "' of " + field +
                                     " is not supported (box, sphere and cylinder are); replace it by those");
      }
      const Pose local = read_pose(r, shape_field);
      if (r.peek_count() == 4) r.numbers(4, shape_field + ".color");  // the colour, unused
      const Mat3 rotation = object.rotation * local.rotation;
      const Vec3 center = object.rotation * local.position + object.position;
      std::visit(
          [&](auto& shape) {
            shape.center = center;
            if constexpr (requires { shape.rotation; }) shape.rotation = rotation;
          },
          obstacle);
      obstacles.push_back(obstacle);
    }
  }
  return obstacles;
}

std::vector<Obstacle> load_moveit_scene(const std::filesystem::path& path) {
  // Checked like a config file (regular, at most 16 MB, UTF-8) before it is parsed.
  return parse_moveit_scene(detail::read_input_file(path, "MoveIt scene file"), path.string());
}

}  // namespace sextic
