#pragma once
// The paper scenario's reference values that many test files use, defined once (the tests compile as
// unity builds, so two files may not each define their own).
#include <numbers>
#include <string>
#include <vector>

namespace sextic_test {

inline const std::string kPaper = std::string(SEXTIC_SOURCE_DIR) + "/configs/paper.yaml";
// The paper's optimum G (its Table 2), as numbers and as the CLI's --params text.
inline const std::vector<double> kPaperG{0.2027e-4, 0.5488e-4, -0.0171e-4, -0.3314e-4, 0.0952e-4, 0.2860e-4};
inline const std::string kPaperGText = "0.2027e-4,0.5488e-4,-0.0171e-4,-0.3314e-4,0.0952e-4,0.2860e-4";
// Clear at all 101 samples for the superquadric, but inside its surface near t = 4.84 s.
inline const std::vector<double> kBetweenSamples{0.0211e-4, 0.0, 0.1111e-4, 0.0, 0.1031e-4, 0.0};

}  // namespace sextic_test
