// libFuzzer target: any bytes as a URDF file, read as a scenario's robot: {urdf: ...} is. Bad input
// must end in the reader's documented error (std::invalid_argument naming the file, link or
// joint, or an InputError), never a crash, a hang, undefined behaviour or another exception. The
// chain is asked for from the first link to the last one the text names, and what loads is posed.

#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "sextic/config/urdf.hpp"
#include "sextic/support/error.hpp"

namespace {

// The value of each name="..." of a <link> element, in order (a rough scan; the reader decides).
std::vector<std::string> link_names(const std::string& text) {
  std::vector<std::string> names;
  for (std::size_t at = text.find("<link"); at != std::string::npos && names.size() < 64;
       at = text.find("<link", at + 5)) {
    const std::size_t name = text.find("name=\"", at);
    if (name == std::string::npos || name > at + 200) continue;
    const std::size_t end = text.find('"', name + 6);
    if (end == std::string::npos) break;
    names.push_back(text.substr(name + 6, end - name - 6));
  }
  return names;
}

// One scratch file per process, rewritten for each input (the reader takes a path).
const std::string& scratch_path() {
  static const std::string path = [] {
    std::array<char, 64> name{};
    std::snprintf(name.data(), name.size(), "/tmp/sextic_fuzz_urdf_%d.urdf", static_cast<int>(::getpid()));
    return std::string(name.data());
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string& path = scratch_path();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  } else {
    return 0;
  }
  const std::vector<std::string> names = link_names(text);
  const std::string base = names.empty() ? "base" : names.front(), tip = names.empty() ? "tip" : names.back();
  try {
    const sextic::UrdfRobot model = sextic::load_urdf_model(path, base, tip);
    const sextic::Robot& robot = model.robot;
    std::vector<double> q(robot.dof(), 0.0);
    for (std::size_t j = 0; j < q.size() && j < robot.joint_limits().size(); ++j)
      if (const auto& limit = robot.joint_limits()[j]) q[j] = 0.5 * (limit->lower + limit->upper);
    std::vector<sextic::Vec3> points(robot.arm_point_count());
    robot.arm_points(q, points);
  } catch (const std::invalid_argument&) {
  } catch (const sextic::InputError&) {
  }
  return 0;
}
