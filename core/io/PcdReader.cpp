// PCD reader (PCL's Point Cloud Data format, v0.5-0.7): DATA ascii, binary and
// binary_compressed.
//
// x y z (TYPE F, SIZE 4 or 8) are read, with "intensity" and a packed "rgb"/"rgba" field when
// present; every other field is skipped whatever its size, type and count. Points with a
// non-finite coordinate are dropped: organized clouds (HEIGHT > 1) mark pixels without a
// measurement with NaN, so a PCD with NaNs is normal, not an error. See docs/formats.md.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/ByteCursor.h"
#include "core/io/Lzf.h"
#include "core/io/PointCloudIO.h"
#include "core/io/TextNumber.h"
#include "core/util/Error.h"
#include "core/util/Log.h"

namespace sw {
namespace {

// A record larger than this is not a point cloud (PCL's largest descriptors are a few KB).
constexpr std::size_t kMaxPointSize = std::size_t{1} << 20;

enum class Encoding { Ascii, Binary, BinaryCompressed };

enum class Scalar { F4, F8, U1, U2, U4, U8, I1, I2, I4, I8 };

struct Field {
  std::string name;
  char type = 0;          // 'F', 'U' or 'I'
  std::size_t size = 0;   // bytes per value
  std::size_t count = 1;  // values per point
  Scalar scalar = Scalar::F4;
  std::size_t offset = 0;       // bytes from the start of a binary record
  std::size_t first_token = 0;  // index of its first value on an ascii data line
};

struct Header {
  std::vector<Field> fields;
  std::uint64_t points = 0;
  Encoding encoding = Encoding::Ascii;
  std::size_t point_size = 0;        // bytes per binary record
  std::size_t tokens_per_point = 0;  // values per ascii line
  std::size_t data_offset = 0;       // first byte after the DATA line
  std::uint64_t data_line = 0;       // line number of the first data line
  std::string field_list;            // "x y z intensity", for messages
  std::uint64_t fields_line = 0;     // where FIELDS and TYPE are, for messages
  std::uint64_t type_line = 0;
};

// One header line split into its keyword's values.
struct KeyLine {
  std::vector<std::string_view> values;
  std::uint64_t line = 0;
};

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Splits at blanks into `out`; stops (returning false) once more than `limit` tokens are found.
bool splitTokens(std::string_view s, std::vector<std::string_view>& out, std::size_t limit) {
  out.clear();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isSpace(s[i]))
      ++i;
    if (i == s.size()) break;
    std::size_t j = i;
    while (j < s.size() && !isSpace(s[j]))
      ++j;
    if (out.size() == limit) return false;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return true;
}

std::optional<Scalar> scalarOf(char type, std::size_t size) {
  switch (type) {
    case 'F':
      if (size == 4) return Scalar::F4;
      if (size == 8) return Scalar::F8;
      return std::nullopt;
    case 'U':
      if (size == 1) return Scalar::U1;
      if (size == 2) return Scalar::U2;
      if (size == 4) return Scalar::U4;
      if (size == 8) return Scalar::U8;
      return std::nullopt;
    case 'I':
      if (size == 1) return Scalar::I1;
      if (size == 2) return Scalar::I2;
      if (size == 4) return Scalar::I4;
      if (size == 8) return Scalar::I8;
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

// PCL writes binary data in the writer's byte order; every PCD seen in practice is little-endian.
double loadScalar(const std::byte* p, Scalar s) {
  switch (s) {
    case Scalar::F4:
      return static_cast<double>(loadLittle<float>(p));
    case Scalar::F8:
      return loadLittle<double>(p);
    case Scalar::U1:
      return static_cast<double>(loadLittle<std::uint8_t>(p));
    case Scalar::U2:
      return static_cast<double>(loadLittle<std::uint16_t>(p));
    case Scalar::U4:
      return static_cast<double>(loadLittle<std::uint32_t>(p));
    case Scalar::U8:
      return static_cast<double>(loadLittle<std::uint64_t>(p));
    case Scalar::I1:
      return static_cast<double>(loadLittle<std::int8_t>(p));
    case Scalar::I2:
      return static_cast<double>(loadLittle<std::int16_t>(p));
    case Scalar::I4:
      return static_cast<double>(loadLittle<std::int32_t>(p));
    case Scalar::I8:
      return static_cast<double>(loadLittle<std::int64_t>(p));
  }
  return 0;
}

class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Header parse();

 private:
  [[noreturn]] void fail(std::uint64_t line, const std::string& problem) const {
    throw InputError(name_, InputLocation::atLine(line), problem);
  }
  std::uint64_t single(const KeyLine& k, const char* key) const;
  void checkLength(const std::optional<KeyLine>& k, const char* key, std::size_t n) const;

  std::string_view text_;
  const std::string& name_;
  std::optional<KeyLine> version_, fields_, size_, type_, count_, width_, height_, viewpoint_,
      points_;
};

std::uint64_t HeaderParser::single(const KeyLine& k, const char* key) const {
  std::uint64_t v = 0;
  if (k.values.size() != 1 || !parseNumber(k.values[0], v))
    fail(k.line, std::string(key) + " must be one non-negative integer");
  return v;
}

void HeaderParser::checkLength(const std::optional<KeyLine>& k, const char* key,
                               std::size_t n) const {
  if (k && k->values.size() != n)
    fail(k->line, std::string(key) + " lists " + std::to_string(k->values.size()) +
                      " values but FIELDS names " + std::to_string(n) + " fields");
}

Header HeaderParser::parse() {
  Header h;
  std::uint64_t line_no = 0;
  std::size_t pos = 0;
  bool have_data = false;
  std::vector<std::string_view> tokens;
  while (pos < text_.size() && !have_data) {
    const std::size_t eol = text_.find('\n', pos);
    const std::size_t end = eol == std::string_view::npos ? text_.size() : eol;
    const std::string_view line = text_.substr(pos, end - pos);
    pos = eol == std::string_view::npos ? text_.size() : eol + 1;
    ++line_no;
    // A header line is short; the limit only stops a binary blob from being split in full.
    if (!splitTokens(line, tokens, 4096)) fail(line_no, "header line has too many values");
    if (tokens.empty() || tokens[0].front() == '#') continue;

    const std::string_view key = tokens[0];
    KeyLine value{{tokens.begin() + 1, tokens.end()}, line_no};
    std::optional<KeyLine>* slot = nullptr;
    if (key == "VERSION")
      slot = &version_;
    else if (key == "FIELDS" || key == "COLUMNS")
      slot = &fields_;  // COLUMNS: PCD v0.5
    else if (key == "SIZE")
      slot = &size_;
    else if (key == "TYPE")
      slot = &type_;
    else if (key == "COUNT")
      slot = &count_;
    else if (key == "WIDTH")
      slot = &width_;
    else if (key == "HEIGHT")
      slot = &height_;
    else if (key == "VIEWPOINT")
      slot = &viewpoint_;
    else if (key == "POINTS")
      slot = &points_;
    if (key == "DATA") {
      if (value.values.size() != 1)
        fail(line_no, "DATA must name one encoding (ascii, binary or binary_compressed)");
      const std::string_view enc = value.values[0];
      if (enc == "ascii")
        h.encoding = Encoding::Ascii;
      else if (enc == "binary")
        h.encoding = Encoding::Binary;
      else if (enc == "binary_compressed")
        h.encoding = Encoding::BinaryCompressed;
      else
        fail(line_no, "unknown DATA encoding '" + std::string(enc) +
                          "' (expected ascii, binary or binary_compressed)");
      have_data = true;
      break;
    }
    if (slot == nullptr)
      fail(line_no,
           "unknown header line '" + std::string(key.substr(0, 40)) + "' (is this a PCD file?)");
    if (*slot)
      fail(line_no, "second " + std::string(key) + " line (the first is on line " +
                        std::to_string((*slot)->line) + ")");
    *slot = std::move(value);
  }
  if (!have_data)
    fail(line_no, "missing DATA line: the header ends without saying how the data is stored");
  h.data_offset = pos;
  h.data_line = line_no + 1;

  if (!fields_ || fields_->values.empty()) fail(line_no, "the header has no FIELDS line");
  if (!size_) fail(line_no, "the header has no SIZE line");
  if (!type_) fail(line_no, "the header has no TYPE line");
  const std::size_t n = fields_->values.size();
  h.fields_line = fields_->line;
  h.type_line = type_->line;
  checkLength(size_, "SIZE", n);
  checkLength(type_, "TYPE", n);
  checkLength(count_, "COUNT", n);  // a missing COUNT means 1 for every field

  for (std::size_t f = 0; f < n; ++f) {
    Field field;
    field.name = std::string(fields_->values[f]);
    const std::string_view size = size_->values[f], type = type_->values[f];
    if (!parseNumber(size, field.size))
      fail(size_->line, "SIZE '" + std::string(size.substr(0, 40)) + "' of field '" + field.name +
                            "' is not a number");
    if (type != "F" && type != "U" && type != "I")
      fail(type_->line, "TYPE '" + std::string(type.substr(0, 40)) + "' of field '" + field.name +
                            "' is not F, U or I");
    field.type = type[0];
    const auto scalar = scalarOf(field.type, field.size);
    if (!scalar)
      fail(size_->line, "bad SIZE " + std::to_string(field.size) + " for TYPE " +
                            std::string(type) + " of field '" + field.name +
                            "' (F takes 4 or 8; U and I take 1, 2, 4 or 8)");
    field.scalar = *scalar;
    if (count_ && (!parseNumber(count_->values[f], field.count) || field.count == 0 ||
                   field.count > kMaxPointSize))
      fail(count_->line, "COUNT '" + std::string(count_->values[f].substr(0, 40)) + "' of field '" +
                             field.name + "' is not a count from 1 to " +
                             std::to_string(kMaxPointSize));
    field.offset = h.point_size;
    field.first_token = h.tokens_per_point;
    h.point_size += field.size * field.count;
    h.tokens_per_point += field.count;
    if (h.point_size > kMaxPointSize)
      fail(size_->line, "a point takes more than " + std::to_string(kMaxPointSize) +
                            " bytes; these SIZE and COUNT values are not a point cloud");
    // Only for messages, so kept short.
    if (h.field_list.size() < 200)
      h.field_list += (f == 0 ? "" : " ") + field.name.substr(0, 40);
    else if (h.field_list.back() != '.')
      h.field_list += " ...";
    h.fields.push_back(std::move(field));
  }

  // PCD v0.5 files may lack WIDTH/HEIGHT; POINTS then gives the size of an unorganized cloud.
  if (!width_ && !points_) fail(line_no, "the header has neither WIDTH nor POINTS");
  const std::uint64_t width = width_ ? single(*width_, "WIDTH") : single(*points_, "POINTS");
  const std::uint64_t height = height_ ? single(*height_, "HEIGHT") : 1;
  if (height != 0 && width > std::numeric_limits<std::uint64_t>::max() / height)
    fail(height_->line, "WIDTH x HEIGHT overflows");
  h.points = width * height;
  if (points_) {
    const std::uint64_t points = single(*points_, "POINTS");
    if (points != h.points)
      fail(points_->line, "POINTS " + std::to_string(points) +
                              " does not equal WIDTH x HEIGHT = " + std::to_string(width) + " x " +
                              std::to_string(height) + " = " + std::to_string(h.points));
  }
  return h;
}

// Where one field's first value sits for point i: base + i * stride.
struct Column {
  const std::byte* base = nullptr;
  std::size_t stride = 0;
  Scalar scalar = Scalar::F4;
};

struct Wanted {
  const Field* xyz[3] = {nullptr, nullptr, nullptr};
  const Field* intensity = nullptr;
  const Field* rgb = nullptr;
};

Wanted findFields(const Header& h, const std::string& name) {
  Wanted w;
  const char* axes[3] = {"x", "y", "z"};
  for (const Field& f : h.fields) {
    for (int k = 0; k < 3; ++k)
      if (f.name == axes[k] && !w.xyz[k]) w.xyz[k] = &f;
    if (f.name == "intensity" && f.count == 1 && !w.intensity) w.intensity = &f;
    if ((f.name == "rgb" || f.name == "rgba") && f.size == 4 && f.count == 1 && !w.rgb) w.rgb = &f;
  }
  for (int k = 0; k < 3; ++k) {
    if (!w.xyz[k])
      throw InputError(name, InputLocation::atLine(h.fields_line),
                       std::string("no ") + axes[k] + " field (FIELDS " + h.field_list + ")");
    if (w.xyz[k]->type != 'F' || w.xyz[k]->count != 1)
      throw InputError(
          name, InputLocation::atLine(h.type_line),
          std::string("field ") + axes[k] + " must be one float (TYPE F, SIZE 4 or 8, COUNT 1)");
  }
  return w;
}

// Packed colour: 0x00RRGGBB (rgb) or 0xAARRGGBB (rgba), whatever TYPE says.
std::array<std::uint8_t, 3> unpackColor(std::uint32_t v) {
  return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
          static_cast<std::uint8_t>(v)};
}

class Reader {
 public:
  Reader(const Wanted& w, const std::string& name, const CloudReadOptions& options)
      : w_(w), name_(name), origin_(options.origin) {
    if (origin_) builder_ = PointCloudBuilder(*origin_);
  }

  void reserve(std::size_t n) { builder_.reserve(n); }

  // One point from binary records (AoS or SoA, as the columns say).
  // `at` is where the point is in the file, for messages.
  void addBinary(const Column (&xyz)[3], const Column* intensity, const Column* rgb, std::size_t i,
                 std::size_t at) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
      p[k] = loadScalar(xyz[k].base + i * xyz[k].stride, xyz[k].scalar);
    if (!accept(p, InputLocation::atByte(at))) return;
    if (intensity)
      builder_.addIntensity(static_cast<float>(
          loadScalar(intensity->base + i * intensity->stride, intensity->scalar)));
    if (rgb) builder_.addColor(unpackColor(loadLittle<std::uint32_t>(rgb->base + i * rgb->stride)));
  }

  // One ascii data line, already split into exactly tokens_per_point values.
  void addAscii(const std::vector<std::string_view>& tokens, std::uint64_t line) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      const Field& f = *w_.xyz[k];
      const std::string_view t = tokens[f.first_token];
      bool ok = false;
      // F4 is parsed as a float, as PCL does: going through double could round twice.
      if (f.scalar == Scalar::F4) {
        float v = 0;
        ok = parseNumber(t, v);
        p[k] = static_cast<double>(v);
      } else {
        ok = parseNumber(t, p[k]);
      }
      if (!ok) failNumber(line, t, f);
    }
    if (!accept(p, InputLocation::atLine(line))) return;
    if (w_.intensity) {
      const std::string_view t = tokens[w_.intensity->first_token];
      double v = 0;
      if (!parseNumber(t, v)) failNumber(line, t, *w_.intensity);
      builder_.addIntensity(static_cast<float>(v));
    }
    if (w_.rgb) builder_.addColor(unpackColor(asciiColor(tokens[w_.rgb->first_token], line)));
  }

  PointCloud finish() && {
    // Dropping NaN points is normal for organized clouds; say so only at debug level.
    if (dropped_ > 0)
      log(LogLevel::Debug, name_ + ": dropped " + std::to_string(dropped_) +
                               " points without a measurement (NaN coordinates)");
    return std::move(builder_).finish();
  }

 private:
  // Adds a point in absolute coordinates, or drops it (false) when it has no measurement.
  bool accept(const Eigen::Vector3d& p, const InputLocation& where) {
    if (!p.allFinite()) {
      ++dropped_;
      return false;
    }
    if (!origin_) {
      // As PointCloudBuilder would: the first point rounded to whole metres (+ 0.0 turns -0
      // into 0). Known here so that the check below can use it.
      origin_ = (p.array().round() + 0.0).matrix();
      builder_ = PointCloudBuilder(*origin_);
    }
    // F8 coordinates can be finite yet beyond what a float holds relative to the origin.
    if (!((p - *origin_).cwiseAbs().maxCoeff() <
          static_cast<double>(std::numeric_limits<float>::max())))
      throw InputError(name_, where,
                       "a point lies too far from the origin to be stored as a float "
                       "(coordinates beyond 3e38 m)");
    builder_.add(p);
    return true;
  }

  [[noreturn]] void failNumber(std::uint64_t line, std::string_view t, const Field& f) const {
    throw InputError(name_, InputLocation::atLine(line),
                     "'" + std::string(t.substr(0, 40)) +
                         "' is not a number, or out of range (field " + f.name + ")");
  }

  // PCL >= 1.8 writes a packed colour as an unsigned integer even when TYPE says F (a float
  // printed in decimal would lose bits, and opaque colours can be NaN). Older writers printed
  // the float itself, whose bit pattern is the colour.
  std::uint32_t asciiColor(std::string_view t, std::uint64_t line) const {
    std::uint64_t u = 0;
    if (parseNumber(t, u)) {
      if (u <= std::numeric_limits<std::uint32_t>::max()) return static_cast<std::uint32_t>(u);
    } else if (w_.rgb->type == 'I') {
      std::int64_t s = 0;
      if (parseNumber(t, s) && s >= std::numeric_limits<std::int32_t>::min())
        return static_cast<std::uint32_t>(s);
    } else if (w_.rgb->type == 'F') {
      float f = 0;
      if (parseNumber(t, f)) return std::bit_cast<std::uint32_t>(f);
    }
    failNumber(line, t, *w_.rgb);
  }

  const Wanted& w_;
  const std::string& name_;
  std::optional<Eigen::Vector3d> origin_;
  PointCloudBuilder builder_;
  std::size_t dropped_ = 0;
};

void readAscii(const Header& h, std::string_view text, Reader& reader, const std::string& name) {
  std::size_t pos = h.data_offset;
  std::uint64_t line_no = h.data_line;
  // Each value takes at least one character and one separator.
  reader.reserve(static_cast<std::size_t>(
      std::min<std::uint64_t>(h.points, (text.size() - pos) / (2 * h.tokens_per_point) + 1)));
  std::vector<std::string_view> tokens;
  std::uint64_t read = 0;
  for (; pos < text.size(); ++line_no) {
    const std::size_t eol = text.find('\n', pos);
    const std::size_t end = eol == std::string_view::npos ? text.size() : eol;
    const std::string_view line = text.substr(pos, end - pos);
    pos = eol == std::string_view::npos ? text.size() : eol + 1;
    const bool fits = splitTokens(line, tokens, h.tokens_per_point);
    if (fits && tokens.empty()) continue;
    if (read == h.points)
      throw InputError(name, InputLocation::atLine(line_no),
                       "more data lines than POINTS (" + std::to_string(h.points) + ") declares");
    if (!fits || tokens.size() != h.tokens_per_point)
      throw InputError(name, InputLocation::atLine(line_no),
                       "expected " + std::to_string(h.tokens_per_point) + " values (FIELDS " +
                           h.field_list + "), found " +
                           (fits ? std::to_string(tokens.size()) : std::string("more")));
    reader.addAscii(tokens, line_no);
    ++read;
  }
  if (read < h.points)
    throw InputError(name, InputLocation::atLine(line_no),
                     "truncated data: the data ends after " + std::to_string(read) + " of " +
                         std::to_string(h.points) + " points");
}

// Reads every point through columns: AoS records (binary) or SoA planes (binary_compressed).
// Reads every point through columns: AoS records (binary) or SoA planes (binary_compressed).
// `data_at` is the file offset of the data, for messages.
void readColumns(const Header& h, const Wanted& w, const std::byte* data, std::size_t data_at,
                 bool planar, Reader& reader) {
  const auto n = static_cast<std::size_t>(h.points);
  const auto column = [&](const Field& f) {
    // In SoA data each field's values are contiguous; the plane of field f starts after the
    // planes of all earlier fields, i.e. at n times its AoS record offset.
    return planar ? Column{data + n * f.offset, f.size * f.count, f.scalar}
                  : Column{data + f.offset, h.point_size, f.scalar};
  };
  const Column xyz[3] = {column(*w.xyz[0]), column(*w.xyz[1]), column(*w.xyz[2])};
  std::optional<Column> intensity, rgb;
  if (w.intensity) intensity = column(*w.intensity);
  if (w.rgb) rgb = column(*w.rgb);
  reader.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    reader.addBinary(xyz, intensity ? &*intensity : nullptr, rgb ? &*rgb : nullptr, i,
                     planar ? data_at : data_at + i * h.point_size);
}

}  // namespace

PointCloud parsePcd(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const Header h = HeaderParser(text, name).parse();
  const Wanted w = findFields(h, name);
  Reader reader(w, name, options);

  if (h.encoding == Encoding::Ascii) {
    readAscii(h, text, reader, name);
    return std::move(reader).finish();
  }

  ByteCursor in(bytes, name);
  in.seek(h.data_offset, "the point data");
  const std::size_t present = in.remaining();
  const bool overflow = h.points > std::numeric_limits<std::size_t>::max() / h.point_size;
  const std::uint64_t data_size = overflow ? 0 : h.points * h.point_size;

  if (h.encoding == Encoding::Binary) {
    if (overflow || data_size > present)
      in.fail("truncated data: the header declares " + std::to_string(h.points) + " points of " +
              std::to_string(h.point_size) + " bytes, but only " + std::to_string(present) +
              " bytes follow the header");
    const std::size_t data_at = in.offset();
    const auto records = in.take(static_cast<std::size_t>(data_size), "the point data");
    readColumns(h, w, records.data(), data_at, false, reader);
    return std::move(reader).finish();
  }

  const auto compressed_size = in.read<std::uint32_t>("the compressed size");
  const std::size_t uncompressed_at = in.offset();
  const auto uncompressed_size = in.read<std::uint32_t>("the uncompressed size");
  if (compressed_size > in.remaining())
    in.fail(uncompressed_at - 4, "truncated data: the compressed size is " +
                                     std::to_string(compressed_size) + " bytes, but only " +
                                     std::to_string(in.remaining()) + " bytes follow");
  if (overflow || uncompressed_size != data_size)
    in.fail(uncompressed_at, "uncompressed size " + std::to_string(uncompressed_size) +
                                 " does not match POINTS x point size = " +
                                 std::to_string(h.points) + " x " + std::to_string(h.point_size));
  // Checked before allocating: a lying header cannot make us reserve more than LZF can produce.
  if (uncompressed_size > kLzfMaxExpansion * std::uint64_t{compressed_size})
    in.fail(uncompressed_at, "uncompressed size " + std::to_string(uncompressed_size) +
                                 " is more than LZF can produce from " +
                                 std::to_string(compressed_size) + " bytes (at most " +
                                 std::to_string(kLzfMaxExpansion) + " times)");
  const std::size_t lzf_at = in.offset();
  std::vector<std::byte> planes(uncompressed_size);
  lzfDecompress(in.take(compressed_size, "the compressed data"), planes, name, lzf_at);
  readColumns(h, w, planes.data(), lzf_at, true, reader);
  return std::move(reader).finish();
}

}  // namespace sw
