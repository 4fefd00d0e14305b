#pragma once
// Scenarios from YAML files (docs/config.md): every field checked, with the file, line, column and
// field of anything wrong; robots from DH rows, general chains or URDF, obstacles inline or from a
// MoveIt .scene file.

#include <filesystem>
#include <string>
#include <string_view>

#include "sextic/problem/scenario.hpp"

namespace sextic {

// Throws InputError (file, line, column, field) on any problem with the file or its content.
Scenario load_scenario(const std::filesystem::path& path);
Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name);

// The paper's experiment (configs/paper.yaml holds the same values).
Scenario paper_scenario();

}  // namespace sextic
