#pragma once
// The paper's arm as a scenario's robot section (modified DH, mm), for tests that write their own
// scenario around it; append more robot fields (joint_limits: ...) and the other sections.

namespace sextic_test {

inline constexpr const char* kPaperArmYaml = R"(
robot:
  convention: modified
  dh:
    - {a: 0, alpha: 0, d: 144}
    - {a: 0, alpha: -pi/2, d: 0, offset: -pi/2}
    - {a: 264, alpha: 0, d: 0}
    - {a: 236, alpha: 0, d: 106, offset: -pi/2}
    - {a: 0, alpha: -pi/2, d: 114}
    - {a: 0, alpha: pi/2, d: 67}
)";

}  // namespace sextic_test
