#pragma once
// Result files are written whole or not at all: every file goes to a temporary name in the target
// folder first, and only when all of them are written are they renamed into place.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sextic::cli {

class OutputSet {
 public:
  explicit OutputSet(std::filesystem::path directory) : directory_(std::move(directory)) {}
  void add(const std::string& name, std::string content) { files_.emplace_back(name, std::move(content)); }
  // Throws InputError naming the folder or file when anything cannot be written; leaves no
  // temporary file behind.
  void commit() const;

 private:
  std::filesystem::path directory_;
  std::vector<std::pair<std::string, std::string>> files_;
};

// Shortest text that reads back as the same double ("nan"/"inf" are never written: callers
// turn non-finite values into empty CSV cells or JSON null).
std::string format_number(double value);

}  // namespace sextic::cli
