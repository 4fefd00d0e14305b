#pragma once
// A bench output file read whole (suite.json, a front's CSV) when it is read back.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sextic::bench::detail {

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace sextic::bench::detail
