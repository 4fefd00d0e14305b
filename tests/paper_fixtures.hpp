#pragma once
// The paper scenario's reference values that many test files use, defined once (the tests compile as
// unity builds, so two files may not each define their own).
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "sextic/model/obstacle.hpp"

namespace sextic_test {

inline const std::string kPaper = std::string(SEXTIC_SOURCE_DIR) + "/configs/paper.yaml";
// The paper's optimum G (its Table 2), as numbers and as the CLI's --params text.
inline const std::vector<double> kPaperG{0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4};
inline const std::string kPaperGText = "0.2027e-4,0.5488e-4,-0.0171e-4,-0.3314e-4,0.0952e-4,0.2860e-4";
// Clear at all 101 samples for the superquadric, but inside its surface near t = 4.84 s.
inline const std::vector<double> kBetweenSamples{0.0211e-4, 0.0, 0.1111e-4, 0.0, 0.1031e-4, 0.0};

// `count` random boxes, spheres and cylinders (in turn) around the paper arm's workspace, drawn from
// `rng` (which the caller may draw on after).
inline std::vector<sextic::Obstacle> random_obstacles(int count, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> where(-600.0, 600.0), size(30.0, 200.0), angle(-3.0, 3.0);
  std::vector<sextic::Obstacle> obstacles;
  for (int i = 0; i < count; ++i) {
    const sextic::Vec3 c(where(rng), where(rng), 300.0 + where(rng) / 2);
    const sextic::Mat3 r = sextic::rotation_from_rpy(angle(rng), angle(rng), angle(rng));
    if (i % 3 == 0)
      obstacles.push_back(sextic::Box{c, sextic::Vec3(size(rng), size(rng), size(rng)), r});
    else if (i % 3 == 1)
      obstacles.push_back(sextic::Sphere{c, size(rng) / 2});
    else
      obstacles.push_back(sextic::Cylinder{c, size(rng) / 4, size(rng), r});
  }
  return obstacles;
}

}  // namespace sextic_test
