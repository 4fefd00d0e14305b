#pragma once
// Reading a config or suite file: checked to be a regular file of a sane size and UTF-8 text before
// anything parses it, so /dev/zero, a huge log or a stray byte is an input error with a location,
// not a hang, a memory blow-up or a failure after the optimization (when the JSON is written).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "sextic/support/error.hpp"
#include "sextic/support/input_limits.hpp"

namespace sextic::detail {

// Line and column (1-based, in characters) of the first byte that is not valid UTF-8, or {0, 0}.
inline std::pair<int, int> first_invalid_utf8(const std::string& text, unsigned char& byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    std::uint32_t code = 0;
    if (c < 0x80)
      length = 1, code = c;
    else if ((c & 0xE0) == 0xC0)
      length = 2, code = c & 0x1Fu;
    else if ((c & 0xF0) == 0xE0)
      length = 3, code = c & 0x0Fu;
    else if ((c & 0xF8) == 0xF0)
      length = 4, code = c & 0x07u;
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xC0) == 0x80;
      code = (code << 6) | (next & 0x3Fu);
    }
    // Overlong forms, surrogates and values past U+10FFFF are not UTF-8 either.
    static constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (valid && length > 1 && (code < kSmallest[length] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF))
      valid = false;
    if (!valid) {
      byte = c;
      return {line, column};
    }
    if (c == '\n')
      ++line, column = 1;
    else
      ++column;
    i += length;
  }
  return {0, 0};
}

// The whole text of a config or suite file (`what` names it in messages).
inline std::string read_input_file(const std::filesystem::path& path, const std::string& what) {
  const SourceLocation file{path.string(), 0, 0};
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  // A missing file keeps the plain message; any other refusal (a symlink loop, a permission) says why.
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw InputError(file, "", "cannot open the file: " + ec.message());
  if (ec || !std::filesystem::exists(status)) throw InputError(file, "", "cannot open the file");
  if (std::filesystem::is_directory(status)) throw InputError(file, "", "is a directory, not a " + what);
  if (!std::filesystem::is_regular_file(status))
    throw InputError(file, "", "is not a regular file (a device, pipe or socket?), not a " + what);
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxInputBytes)
    throw InputError(file, "",
                     "is " + std::to_string(size) + " bytes; a " + what + " is at most " +
                         std::to_string(kMaxInputBytes >> 20) + " MB (docs/reliability.md)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file, "", "cannot read the file");
  // The file may have grown since file_size.
  if (text.str().size() > kMaxInputBytes)
    throw InputError(file, "",
                     "is over " + std::to_string(kMaxInputBytes >> 20) + " MB; a " + what + " is at most that");
  unsigned char byte = 0;
  if (const auto [line, column] = first_invalid_utf8(text.str(), byte); line > 0) {
    static const char* hex = "0123456789ABCDEF";
    throw InputError(
        {path.string(), line, column}, "",
        std::string("invalid UTF-8 byte 0x") + hex[byte >> 4] + hex[byte & 15] + " (a " + what + " is UTF-8 text)");
  }
  return text.str();
}

// Records where each document starts; the events themselves are not needed.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

inline SourceLocation yaml_location(const std::string& source, const YAML::Mark& mark) {
  return {source, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

// Parses one YAML document; a second one in the same file is an error, not silently dropped.
// yaml-cpp 0.7's LoadAll never returns on some malformed input (a stray ',' makes its parser report
// an empty document at the same place forever, allocating as it goes: found by fuzzing), so the
// documents are walked here a bounded number of times and a document that does not advance is an error.
inline YAML::Node load_single_document(const std::string& text, const std::string& source) {
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts documents;
    for (int call = 0; call < 3 && parser.HandleNextDocument(documents); ++call) {
      const auto& starts = documents.starts;
      if (starts.size() >= 2 && starts.back().pos == starts[starts.size() - 2].pos)
        throw InputError(yaml_location(source, starts.back()), "",
                         "malformed YAML: no document, key or value can start here");
    }
    if (documents.starts.size() > 1)
      throw InputError(yaml_location(source, documents.starts[1]), "",
                       "a second YAML document (after '---'): a file holds one; remove it or put it in its own file");
    return documents.starts.empty() ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_location(source, e.mark), "", "malformed YAML: " + e.msg);
  }
}

}  // namespace sextic::detail
