#pragma once
// A small, strict argument parser: options are declared, unknown ones are usage errors, and
// numbers are checked.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sw::cli {

struct OptionSpec {
  std::string name;        // "--out"
  std::string value_name;  // "DIR"; empty for a flag
  std::string help;
};

class Args {
 public:
  // Parses argv[first..]. Throws UsageError for unknown options, missing values, or a wrong
  // number of positional arguments.
  Args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs,
       std::size_t min_positional, std::size_t max_positional);

  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string required(const std::string& name) const;
  double number(const std::string& name, double fallback, double min, double max) const;
  long integer(const std::string& name, long fallback, long min, long max) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
  std::vector<std::string> positional_;
};

// Checks, before any work is done, that an output file can be created where `path` says: its
// directory exists and `path` is not itself a directory. Throws UsageError naming `option`.
void checkOutputFile(const std::string& option, const std::filesystem::path& path);

}  // namespace sw::cli
