// XYZ / CSV / PTS text reader: one point per line, "x y z [more columns]".
//
// Fields are separated by whitespace, commas or semicolons; the separator is fixed by the first
// line that is not a comment, so a German "1,5;2,5;3,0" is refused rather than misread. The file
// is scanned in place (no string per line) and numbers go through std::from_chars, which ignores
// the locale.
//
// Columns beyond x y z, when there is no header line to name them:
//   4 or 5 columns          x y z intensity [...]
//   6 columns               x y z r g b when columns 4-6 are integers 0..255 on every line;
//                           otherwise nothing is taken (such files usually hold normals)
//   7 or more columns       x y z intensity, and r g b from columns 5-7 when they are 0..255
//                           integers on every line
// A header line ("x,y,z" or "X;Y;Z;Intensity") names the columns instead: x/y/z, intensity
// (intensity, scalar_intensity, i) and red/green/blue (or r/g/b), case-insensitive.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/io/PointCloudIO.h"
#include "core/io/TextNumber.h"
#include "core/util/Error.h"

namespace sw {
namespace {

// Larger magnitudes (metres) cannot be real coordinates, and their difference from the origin
// could overflow a float.
constexpr double kMaxCoordinate = 1e18;
// More columns than this on a line is not a point cloud.
constexpr std::size_t kMaxColumns = 64;

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back()))
    s.remove_suffix(1);
  return s;
}

bool isByte(double v) {
  return v >= 0 && v <= 255 && v == std::floor(v);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// Splits one line into fields without allocating. '\0' as separator means runs of whitespace.
struct Fields {
  std::array<std::string_view, kMaxColumns> f;
  std::size_t n = 0;
  bool too_many = false;
};

void split(std::string_view line, char sep, Fields& out) {
  out.n = 0;
  out.too_many = false;
  const auto push = [&](std::string_view field) {
    if (out.n == kMaxColumns)
      out.too_many = true;
    else
      out.f[out.n++] = field;
  };
  if (sep == '\0') {
    std::size_t i = 0;
    while (true) {
      while (i < line.size() && isBlank(line[i]))
        ++i;
      if (i == line.size()) return;
      std::size_t j = i;
      while (j < line.size() && !isBlank(line[j]))
        ++j;
      push(line.substr(i, j - i));
      i = j;
    }
  }
  std::size_t i = 0;
  while (true) {
    const std::size_t j = line.find(sep, i);
    if (j == std::string_view::npos) {
      // A trailing separator ("1,2,3,") does not open an empty last column.
      if (i < line.size() || out.n == 0) push(trim(line.substr(i)));
      return;
    }
    push(trim(line.substr(i, j - i)));
    i = j + 1;
  }
}

// Where each kind of value lives; npos when absent.
struct Columns {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t count = 0;
  std::array<std::size_t, 3> xyz{0, 1, 2};
  std::size_t intensity = npos;
  std::array<std::size_t, 3> rgb{npos, npos, npos};
  bool rgb_named = false;  // named by a header: values that are not 0..255 are an error
};

Columns columnsFromHeader(const Fields& names, std::size_t line, const std::string& file) {
  Columns c;
  c.count = names.n;
  std::array<bool, 3> have{};
  for (std::size_t k = 0; k < names.n; ++k) {
    const std::string n = lower(names.f[k]);
    const auto set = [&](std::size_t& slot) {
      if (slot == Columns::npos) slot = k;
    };
    if (n == "x" || n == "y" || n == "z") {
      const std::size_t axis = static_cast<std::size_t>(n[0] - 'x');
      if (!have[axis]) c.xyz[axis] = k;
      have[axis] = true;
    } else if (n == "intensity" || n == "scalar_intensity" || n == "i") {
      set(c.intensity);
    } else if (n == "red" || n == "r") {
      set(c.rgb[0]);
    } else if (n == "green" || n == "g") {
      set(c.rgb[1]);
    } else if (n == "blue" || n == "b") {
      set(c.rgb[2]);
    }
  }
  // A header that does not name all of x, y and z keeps the first three columns as x y z.
  if (!(have[0] && have[1] && have[2])) c.xyz = {0, 1, 2};
  if (names.n < 3)
    throw InputError(
        file, InputLocation::atLine(line),
        "header line names only " + std::to_string(names.n) + " columns; x, y and z are needed");
  c.rgb_named =
      std::none_of(c.rgb.begin(), c.rgb.end(), [](std::size_t k) { return k == Columns::npos; });
  if (!c.rgb_named) c.rgb = {Columns::npos, Columns::npos, Columns::npos};
  return c;
}

Columns columnsFromCount(std::size_t n) {
  Columns c;
  c.count = n;
  if (n == 4 || n == 5 || n >= 7) c.intensity = 3;
  if (n == 6) c.rgb = {3, 4, 5};
  if (n >= 7) c.rgb = {4, 5, 6};
  return c;
}

// One pass over the text. The first content line may be a header or a PTS point count, and it
// fixes the separator; every later line must have the same number of columns.
class XyzParser {
 public:
  XyzParser(std::string_view text, const std::string& name, const CloudReadOptions& options)
      : text_(text),
        name_(name),
        builder_(options.origin ? PointCloudBuilder(*options.origin) : PointCloudBuilder()) {}

  PointCloud parse() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);  // UTF-8 byte order mark
    std::size_t pos = 0;
    while (pos < text_.size()) {
      const std::size_t nl = text_.find('\n', pos);
      const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
      const std::string_view line = trim(text_.substr(pos, end - pos));
      pos = nl == std::string_view::npos ? text_.size() : nl + 1;
      ++line_no_;
      if (line.empty() || line[0] == '#' || line.substr(0, 2) == "//") continue;
      if (first_) {
        first_ = false;
        // ';' is never a decimal mark, so it wins over ','; plain whitespace otherwise.
        sep_ = line.find(';') != std::string_view::npos   ? ';'
               : line.find(',') != std::string_view::npos ? ','
                                                          : '\0';
        splitLine(line);
        if (headerOrCount()) continue;
      } else {
        splitLine(line);
      }
      dataLine();
    }
    if (pts_count_ && *pts_count_ != n_points_)
      fail("the point-count line says " + std::to_string(*pts_count_) + " points, but " +
           std::to_string(n_points_) + " follow");
    PointCloud cloud = std::move(builder_).finish();
    cloud.intensity = std::move(intensity_);
    if (rgb_ok_) cloud.rgb = std::move(rgb_);
    return cloud;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(name_, InputLocation::atLine(line_no_), problem);
  }

  void splitLine(std::string_view line) {
    split(line, sep_, fields_);
    if (fields_.too_many) fail("more than " + std::to_string(kMaxColumns) + " columns");
  }

  // True when the first content line is a header (no field is a number) or a PTS point count.
  bool headerOrCount() {
    std::size_t numeric = 0;
    for (std::size_t k = 0; k < fields_.n; ++k)
      numeric += parseDouble(fields_.f[k]).has_value();
    if (numeric == 0) {
      cols_ = columnsFromHeader(fields_, line_no_, name_);
      return true;
    }
    if (fields_.n == 1 && sep_ == '\0') {
      const std::string_view f = fields_.f[0];
      std::uint64_t v = 0;
      const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec == std::errc() && p == f.data() + f.size()) {
        pts_count_ = v;
        return true;
      }
    }
    return false;
  }

  void dataLine() {
    if (fields_.n < 3)
      fail("too few columns: " + std::to_string(fields_.n) + " (x, y and z are needed)");
    if (!cols_) {
      cols_ = columnsFromCount(fields_.n);
      first_data_line_ = line_no_;
    } else if (fields_.n != cols_->count) {
      fail("inconsistent column count: " + std::to_string(fields_.n) + " columns, but " +
           (first_data_line_ ? "line " + std::to_string(first_data_line_)
                             : std::string("the header")) +
           " has " + std::to_string(cols_->count));
    } else if (!first_data_line_) {
      first_data_line_ = line_no_;
    }
    for (std::size_t k = 0; k < fields_.n; ++k) {
      // Every column must be a number, used or not: a stray word means a broken file.
      const auto v = parseDouble(fields_.f[k]);
      if (!v) {
        std::string problem = "non-numeric field " + quotedToken(fields_.f[k]) + " in column " +
                              std::to_string(k + 1);
        if (sep_ == ';' && fields_.f[k].find(',') != std::string_view::npos)
          problem += " (decimal commas are not supported)";
        fail(problem);
      }
      values_[k] = *v;
    }
    const Columns& c = *cols_;
    const Eigen::Vector3d p(values_[c.xyz[0]], values_[c.xyz[1]], values_[c.xyz[2]]);
    if (!p.allFinite()) fail("non-finite coordinate (NaN or infinity)");
    if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) fail("coordinate out of range");
    builder_.add(p);
    ++n_points_;
    if (c.intensity != Columns::npos) {
      const auto v = static_cast<float>(values_[c.intensity]);
      if (!std::isfinite(v)) fail("non-finite intensity (NaN, infinity or too large for a float)");
      intensity_.push_back(v);
    }
    if (c.rgb[0] != Columns::npos && rgb_ok_) colour();
  }

  void colour() {
    const Columns& c = *cols_;
    std::array<std::uint8_t, 3> rgb{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double v = values_[c.rgb[k]];
      if (isByte(v)) {
        rgb[k] = static_cast<std::uint8_t>(v);
      } else if (c.rgb_named) {
        fail("colour value " + quotedToken(fields_.f[c.rgb[k]]) + " is not an integer 0..255");
      } else {  // not colours after all
        rgb_ok_ = false;
        rgb_.clear();
        rgb_.shrink_to_fit();
        return;
      }
    }
    rgb_.push_back(rgb);
  }

  std::string_view text_;
  const std::string& name_;
  PointCloudBuilder builder_;
  std::vector<float> intensity_;
  std::vector<std::array<std::uint8_t, 3>> rgb_;
  bool rgb_ok_ = true;  // every line so far has 0..255 integers in the colour columns

  char sep_ = '\0';
  bool first_ = true;  // no content line seen yet
  std::optional<Columns> cols_;
  std::optional<std::uint64_t> pts_count_;  // from a Leica PTS point-count line
  std::uint64_t line_no_ = 0, first_data_line_ = 0, n_points_ = 0;
  Fields fields_;
  std::array<double, kMaxColumns> values_{};
};

}  // namespace

PointCloud parseXyz(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return XyzParser(text, name, options).parse();
}

}  // namespace sw
