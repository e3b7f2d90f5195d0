#include "core/cli/Args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/util/Error.h"

namespace sw::cli {
namespace {

std::string shortNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

Args::Args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs,
           std::size_t min_positional, std::size_t max_positional) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a, inline_value;
      bool has_inline = false;
      if (const auto eq = a.find('='); eq != std::string::npos) {
        name = a.substr(0, eq);
        inline_value = a.substr(eq + 1);
        has_inline = true;
      }
      const auto spec = std::find_if(specs.begin(), specs.end(),
                                     [&](const OptionSpec& s) { return s.name == name; });
      if (spec == specs.end()) throw UsageError("unknown option " + name);
      if (spec->value_name.empty()) {
        if (has_inline) throw UsageError(name + " takes no value");
        flags_[name] = true;
      } else if (has_inline) {
        values_[name] = inline_value;
      } else {
        if (i + 1 >= argv.size())
          throw UsageError(name + " needs a value (" + spec->value_name + ")");
        values_[name] = argv[++i];
      }
    } else {
      positional_.push_back(a);
    }
  }
  if (positional_.size() < min_positional) throw UsageError("missing argument");
  if (positional_.size() > max_positional)
    throw UsageError("unexpected argument '" + positional_[max_positional] + "'");
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::required(const std::string& name) const {
  auto v = value(name);
  if (!v) throw UsageError(name + " is required");
  return *v;
}

double Args::number(const std::string& name, double fallback, double min, double max) const {
  const auto v = value(name);
  if (!v) return fallback;
  double x = 0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  if (ec != std::errc() || ptr != v->data() + v->size() || !std::isfinite(x))
    throw UsageError(name + ": '" + *v + "' is not a number");
  if (x < min || x > max)
    throw UsageError(name + ": " + *v + " is outside [" + shortNumber(min) + ", " +
                     shortNumber(max) + "]");
  return x;
}

long Args::integer(const std::string& name, long fallback, long min, long max) const {
  const auto v = value(name);
  if (!v) return fallback;
  long x = 0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  if (ec != std::errc() || ptr != v->data() + v->size())
    throw UsageError(name + ": '" + *v + "' is not an integer");
  if (x < min || x > max)
    throw UsageError(name + ": " + *v + " is outside [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return x;
}

void checkOutputFile(const std::string& option, const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw UsageError(option + ": " + path.string() + " is a directory; give a file name");
  const fs::path dir = path.parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw UsageError(option + ": directory " + dir.string() + " does not exist");
}

}  // namespace sw::cli
