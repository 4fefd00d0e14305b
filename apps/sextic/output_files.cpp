#include "output_files.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include "sextic/support/error.hpp"

namespace sextic::cli {

std::string format_number(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void OutputSet::commit() const {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw InputError({directory_.string(), 0, 0}, "--out", "cannot create the folder: " + ec.message());
  std::vector<std::filesystem::path> written;
  const std::string suffix = ".tmp-" + std::to_string(::getpid());
  auto discard = [&] {
    for (const auto& p : written) std::filesystem::remove(p, ec);
  };
  for (const auto& [name, content] : files_) {
    const auto temp = directory_ / (name + suffix);
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (out) written.push_back(temp);
    out << content;
    out.flush();
    if (!out) {
      discard();
      throw InputError({(directory_ / name).string(), 0, 0}, "--out", "cannot write the file");
    }
  }
  for (std::size_t i = 0; i < files_.size(); ++i) {
    std::filesystem::rename(written[i], directory_ / files_[i].first, ec);
    if (ec) {
      discard();
      throw InputError({(directory_ / files_[i].first).string(), 0, 0}, "--out",
                       "cannot replace the file: " + ec.message());
    }
  }
}

}  // namespace sextic::cli
