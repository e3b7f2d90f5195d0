#include "core/util/Error.h"

namespace sw {
namespace {

std::string compose(const std::string& file, const InputLocation& where,
                    const std::string& problem) {
  std::string out = file;
  const std::string loc = where.describe();
  if (!loc.empty()) out += ": " + loc;
  out += ": " + problem;
  return out;
}

}  // namespace

std::string InputLocation::describe() const {
  if (line) return "line " + std::to_string(*line);
  if (byte_offset) return "byte " + std::to_string(*byte_offset);
  return key;
}

InputError::InputError(std::string file, InputLocation where, std::string problem)
    : std::runtime_error(compose(file, where, problem)),
      file_(std::move(file)),
      where_(std::move(where)),
      problem_(std::move(problem)) {}

InputError::InputError(std::string file, std::string problem)
    : InputError(std::move(file), InputLocation{}, std::move(problem)) {}

std::string quotedToken(std::string_view token) {
  std::string out = "\"";
  for (std::size_t i = 0; i < token.size() && i < 40; ++i)
    out += (token[i] >= 0x20 && token[i] < 0x7f) ? token[i] : '?';
  if (token.size() > 40) out += "...";
  return out + "\"";
}

std::string displayName(const std::filesystem::path& p) {
  return p.string();
}

}  // namespace sw
